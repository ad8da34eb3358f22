// WsSession's outbound queue over a real loopback socket: a client that stops reading (a tablet
// on weak Wi-Fi) is not cut because of detections, and when it reads again it gets the newest
// detections of each camera, not a backlog.
#include <gtest/gtest.h>

#include <future>
#include <map>
#include <thread>

#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"
#include "server/WsSession.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"
#include "vehicle/backend/SimBackend.hpp"
#include "vehicle/control/AllocationStage.hpp"
#include "vehicle/control/ControlLoop.hpp"
#include "vehicle/core/ManualClock.hpp"

namespace {

using namespace scorpion::server;
using nlohmann::json;
namespace v = scorpion::vehicle;

ServerConfig test_config() {
  ServerConfig c;
  // The ping timeout cuts a client that sends nothing for 1.5 s whatever the queue does; this
  // test is about the queue, so the client's silence must not end the session first.
  c.ws_idle_timeout_s = 30;
  return c;
}

// The server side of /ws as Server builds it (hub, gateway, one WsSession per connection), on
// a network thread of its own. The control loop is built but never started.
struct WsServer {
  // Runs f on the network thread and waits for it.
  template <typename F>
  void on_network(F f) {
    std::packaged_task<void()> task(std::move(f));
    auto done = task.get_future();
    net::post(ioc, [&task] { task(); });
    done.get();
  }
  WsServer() {
    acceptor.async_accept([this](error_code ec, tcp::socket s) {
      ASSERT_FALSE(ec) << ec.message();
      beast::flat_buffer buf;
      Request req;
      http::read(s, buf, req, ec);  // the client sends its upgrade request at once
      ASSERT_FALSE(ec) << ec.message();
      session = std::make_shared<WsSession>(std::move(s), hub, gateway, cfg, 1, "test");
      session->run(std::move(req));
    });
    thread = std::thread([this] { ioc.run(); });
  }
  ~WsServer() {
    on_network([this] { session.reset(); });
    work.reset();
    ioc.stop();
    thread.join();
  }

  ServerConfig cfg = test_config();
  v::core::ManualClock clock;
  v::allocation::ThrusterLayout layout = v::allocation::vectored_6dof_layout();
  v::backend::SimBackend backend{v::sim::SimConfig{}, clock, layout};
  v::control::AllocationStage allocation{layout, cfg.allocation};
  v::control::ControlLoop loop{cfg.control, clock, backend, allocation};
  net::io_context ioc{1};
  VehicleGateway gateway{ioc, loop, clock, cfg};
  WsHub hub{ioc, gateway, cfg.telemetry_hz};
  tcp::acceptor acceptor{ioc, {net::ip::make_address("127.0.0.1"), 0}};
  // The network thread runs until the test ends, even once the session has gone.
  net::executor_work_guard<net::io_context::executor_type> work = net::make_work_guard(ioc);
  std::shared_ptr<WsSession> session;
  std::thread thread;
};

// A client with a small receive buffer, so that not reading fills the path within a few KiB.
struct WsClient {
  explicit WsClient(unsigned short port) {
    auto& sock = beast::get_lowest_layer(ws).socket();
    sock.open(tcp::v4());
    sock.set_option(net::socket_base::receive_buffer_size(4096));
    beast::get_lowest_layer(ws).connect({net::ip::make_address("127.0.0.1"), port});
    ws.handshake("127.0.0.1", "/ws");
  }
  void send(const json& j) { ws.write(net::buffer(j.dump())); }
  // The next message, or an error (a close from the server, or nothing within 5 s).
  json read(error_code& ec) {
    beast::flat_buffer buf;
    bool done = false;
    beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(5));
    ws.async_read(buf, [&](error_code e, std::size_t) {
      ec = e;
      done = true;
    });
    ioc.restart();
    while (!done && ioc.run_one() > 0) {
    }
    if (ec) return nullptr;
    return json::parse(beast::buffers_to_string(buf.cdata()));
  }
  json read_type(const std::string& type) {
    for (;;) {
      error_code ec;
      json m = read(ec);
      if (ec) {
        ADD_FAILURE() << "waiting for '" << type << "': " << ec.message();
        return nullptr;
      }
      if (m["type"] == type) return m;
    }
  }

  net::io_context ioc;
  websocket::stream<beast::tcp_stream> ws{ioc};
};

// A detections message of about 2 KiB (a busy scene), numbered seq.
json detections(const std::string& camera, std::uint64_t seq) {
  json objects = json::array();
  for (int i = 0; i < 20; ++i) {
    objects.push_back({{"cls", "jellyfish"},
                       {"id", i},
                       {"bbox", {10 * i, 20, 30, 40}},
                       {"distance_m", 1.5},
                       {"score", 0.9}});
  }
  return {{"type", "detections"}, {"camera", camera}, {"seq", seq},
          {"t_capture_us", 0},    {"t_mono_ns", 0},   {"rtp_ts", 0},
          {"width", 640},         {"height", 360},    {"objects", objects}};
}

TEST(WsSession, ClientThatStopsReadingGetsNewestDetectionsNotABacklogNorACut) {
  WsServer server;
  WsClient client(server.acceptor.local_endpoint().port());
  client.send({{"type", "hello"}, {"protocol", "1.0"}, {"role", "observer"}});
  client.read_type("welcome");
  client.read_type("state");

  // The client stops reading while two cameras at 30 fps produce 13 s of detections: far more
  // messages (and bytes) than the reliable backlog allows (256, 1 MiB).
  constexpr std::uint64_t kPerCamera = 400;
  const auto limit = server.cfg.ws_backlog_messages;
  ASSERT_GT(2 * kPerCamera, limit);
  for (std::uint64_t seq = 1; seq <= kPerCamera; ++seq) {
    server.on_network([&] {
      server.hub.broadcast_detections("front", detections("front", seq));
      server.hub.broadcast_detections("wide", detections("wide", seq));
    });
  }
  // Let the session run into the full socket before the client reads again.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  server.on_network([] {});

  // Reading again: what the kernel held, then the newest of each camera; never a close.
  std::map<std::string, std::uint64_t> last;
  std::size_t received = 0;
  while (last["front"] < kPerCamera || last["wide"] < kPerCamera) {
    error_code ec;
    const json m = client.read(ec);
    ASSERT_FALSE(ec) << "the session ended after " << received << " detections (" << ec.message()
                     << "; close reason '" << client.ws.reason().reason
                     << "'): a slow client must not be cut because of detections";
    if (m["type"] != "detections") continue;
    const std::string cam = m["camera"];
    const std::uint64_t seq = m["seq"];
    EXPECT_GT(seq, last[cam]) << "detections of one camera arrive in order";
    last[cam] = seq;
    ++received;
  }
  // The socket path holds about 70 of these (128 KiB send buffer, 8 KiB receive buffer);
  // everything else in between was replaced while unsent.
  EXPECT_LT(received, 2 * kPerCamera / 4) << "a backlog was delivered, not the newest";

  // Still a working session: a request gets its answer.
  client.send({{"type", "hello"}, {"protocol", "1.0"}, {"role", "observer"}});
  EXPECT_EQ(client.read_type("welcome")["role"], "observer");
}

}  // namespace
