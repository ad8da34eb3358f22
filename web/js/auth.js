// Logins in the browser. On the console: if the vehicle needs a login and this browser has
// none, go to login.html; otherwise show who is logged in and a log-out button in
// #auth-panel (placed by the layout; appended to the page when absent). On login.html: the
// login form, or the first-run form that creates the first admin.

async function authStatus() {
  const res = await fetch('/api/v1/auth', { cache: 'no-store' });
  return res.json();
}

async function post(path, body) {
  const res = await fetch(path, {
    method: 'POST',
    headers: { 'content-type': 'application/json' },
    body: JSON.stringify(body ?? {}),
  });
  const text = await res.text();
  return { status: res.status, json: text ? JSON.parse(text) : {} };
}

function consolePanel(status) {
  if (!status.required) return; // no accounts in use: nothing to show
  let panel = document.getElementById('auth-panel');
  if (!panel) {
    panel = document.createElement('div');
    panel.id = 'auth-panel';
    document.body.append(panel);
  }
  panel.replaceChildren();
  const who = document.createElement('span');
  who.id = 'auth-user';
  who.textContent = status.session ? `${status.session.name} (${status.session.role})` : 'guest (observer)';
  const button = document.createElement('button');
  button.id = 'auth-logout';
  button.textContent = status.session ? 'Log out' : 'Log in';
  button.addEventListener('click', async () => {
    if (status.session) await post('/api/v1/logout');
    location.href = '/login.html';
  });
  panel.append(who, ' ', button);
}

export async function guardConsole() {
  const status = await authStatus();
  if (status.required && !status.session && (status.setup_needed || !status.anonymous_observers)) {
    location.replace('/login.html');
    return status;
  }
  consolePanel(status);
  return status;
}

async function loginPage() {
  const status = await authStatus();
  const form = document.getElementById('login-form');
  const error = document.getElementById('login-error');
  const setup = status.setup_needed;
  if (setup) {
    document.getElementById('login-title').textContent = 'First run: create the admin account';
    document.getElementById('login-hint').textContent =
      'No account exists on this vehicle yet. The first one is an admin; add the others with ' +
      "'scorpion user add'. The password needs at least 8 characters.";
    document.getElementById('login-submit').textContent = 'Create admin';
  } else if (!status.required) {
    document.getElementById('login-hint').textContent = 'This vehicle needs no login (auth.required is false).';
  }
  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    error.textContent = '';
    const body = {
      name: document.getElementById('login-name').value,
      password: document.getElementById('login-password').value,
    };
    const r = await post(setup ? '/api/v1/setup' : '/api/v1/login', body);
    if (r.status === 200) {
      location.replace('/');
      return;
    }
    error.textContent = r.json.error?.message ?? `the server answered ${r.status}`;
  });
}

if (document.getElementById('login-form')) {
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', loginPage);
  else loginPage();
}
