#!/usr/bin/python3
"""Many light WebRTC viewers of one Janus streaming mountpoint, for the viewer benchmark.

A browser tab decodes and draws every frame; fifty of them do not fit on a small machine next
to Janus. Each viewer here is a real WebRTC peer of Janus (GStreamer's webrtcbin: ICE, DTLS,
SRTP) that depayloads the H.264 and counts access units without decoding them, so the
per-viewer work Janus does is the same as for a browser while the client stays cheap.

All viewers share one Janus session (a handle each) and one long-poll, so N viewers cost N
peer connections and not N HTTP long-polls. Run by tests/bench/server/janus/viewers.mjs:
  light_viewers.py --janus http://10.231.0.2:8088/janus --mountpoint 51 --viewers 49
It prints one JSON line "ready" when every viewer has frames (or --ready-timeout passed), then
reads a line on stdin ("sample"), and answers with one JSON line of per-viewer frame counts;
"quit" (or end of stdin) ends it.
"""

import argparse
import json
import sys
import threading
import time
import urllib.request

import gi

gi.require_version("Gst", "1.0")
gi.require_version("GstWebRTC", "1.0")
gi.require_version("GstSdp", "1.0")
from gi.repository import GLib, Gst, GstSdp, GstWebRTC  # noqa: E402


PROBE_BUFFER = None


class JanusHttp:
    """The few Janus HTTP API requests a streaming viewer needs."""

    def __init__(self, url):
        self.url = url.rstrip("/")
        self.session = None
        self._tx = 0
        self._lock = threading.Lock()

    def post(self, path, body):
        with self._lock:
            self._tx += 1
            body = dict(body, transaction=f"b{self._tx}")
        req = urllib.request.Request(self.url + path, data=json.dumps(body).encode(),
                                     headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(req, timeout=10) as r:
            reply = json.loads(r.read())
        if reply.get("janus") == "error":
            raise RuntimeError(f"Janus refused {body.get('janus')}: {reply['error']}")
        return reply

    def create_session(self):
        self.session = self.post("", {"janus": "create"})["data"]["id"]

    def attach(self):
        return self.post(f"/{self.session}", {"janus": "attach",
                                              "plugin": "janus.plugin.streaming"})["data"]["id"]

    def message(self, handle, body, jsep=None):
        msg = {"janus": "message", "body": body}
        if jsep is not None:
            msg["jsep"] = jsep
        return self.post(f"/{self.session}/{handle}", msg)

    def poll(self):
        """One long-poll: up to 10 events (also keeps the session alive)."""
        with urllib.request.urlopen(f"{self.url}/{self.session}?maxev=10", timeout=40) as r:
            events = json.loads(r.read())
        return events if isinstance(events, list) else [events]


class Viewer:
    """One webrtcbin peer of the mountpoint: counts the access units it depayloads."""

    def __init__(self, index, pipeline, janus, handle):
        self.index = index
        self.janus = janus
        self.handle = handle
        self.frames = 0
        self.first_frame_s = None
        self.started = None
        self.error = None
        self.pipeline = pipeline
        self.webrtc = Gst.ElementFactory.make("webrtcbin", f"v{index}")
        self.webrtc.set_property("bundle-policy", GstWebRTC.WebRTCBundlePolicy.MAX_BUNDLE)
        self.webrtc.connect("pad-added", self._on_pad)
        self.webrtc.connect("notify::ice-gathering-state", self._on_gathering)
        pipeline.add(self.webrtc)
        self.webrtc.sync_state_with_parent()

    def watch(self, mountpoint):
        self.started = time.monotonic()
        self.janus.message(self.handle, {"request": "watch", "id": mountpoint})

    def on_offer(self, sdp_text):
        GLib.idle_add(self._set_offer, sdp_text)

    def _set_offer(self, sdp_text):
        _, sdp = GstSdp.SDPMessage.new_from_text(sdp_text)
        offer = GstWebRTC.WebRTCSessionDescription.new(GstWebRTC.WebRTCSDPType.OFFER, sdp)
        promise = Gst.Promise.new_with_change_func(self._on_remote_set, None)
        self.webrtc.emit("set-remote-description", offer, promise)
        return False

    def _on_remote_set(self, promise, _):
        reply = promise.get_reply()
        if reply is not None and reply.has_field("error"):
            self.error = f"the offer: {reply.get_value('error').message}"
            return
        promise = Gst.Promise.new_with_change_func(self._on_answer, None)
        self.webrtc.emit("create-answer", None, promise)

    def _on_answer(self, promise, _):
        reply = promise.get_reply()
        if reply is None or not reply.has_field("answer"):
            err = reply.get_value("error").message if reply is not None and reply.has_field("error") else "none"
            self.error = f"no answer to Janus's offer: {err}"
            return
        answer = reply.get_value("answer")
        self.webrtc.emit("set-local-description", answer, Gst.Promise.new())

    def _on_gathering(self, *_):
        state = self.webrtc.get_property("ice-gathering-state")
        if state != GstWebRTC.WebRTCICEGatheringState.COMPLETE:
            return
        # Not trickled: the answer goes once, with every candidate in it.
        sdp = self.webrtc.get_property("local-description").sdp.as_text()
        threading.Thread(target=self._start, args=(sdp,), daemon=True).start()

    def _start(self, sdp):
        try:
            self.janus.message(self.handle, {"request": "start"},
                               {"type": "answer", "sdp": sdp, "trickle": False})
        except Exception as e:  # noqa: BLE001 - reported in the result, the others go on
            self.error = str(e)

    def _on_pad(self, _, pad):
        if pad.get_direction() != Gst.PadDirection.SRC:
            return
        depay = Gst.ElementFactory.make("rtph264depay")
        sink = Gst.ElementFactory.make("fakesink")
        sink.set_property("sync", False)
        sink.set_property("async", False)
        for e in (depay, sink):
            self.pipeline.add(e)
        depay.link(sink)
        for e in (depay, sink):
            e.sync_state_with_parent()
        pad.link(depay.get_static_pad("sink"))
        depay.get_static_pad("src").add_probe(PROBE_BUFFER, self._on_access_unit)

    def _on_access_unit(self, *_):
        self.frames += 1
        if self.first_frame_s is None:
            self.first_frame_s = time.monotonic() - self.started
        return Gst.PadProbeReturn.OK


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--janus", required=True, help="Janus's HTTP API, http://host:8088/janus")
    ap.add_argument("--mountpoint", type=int, required=True)
    ap.add_argument("--viewers", type=int, required=True)
    ap.add_argument("--ready-timeout", type=float, default=90)
    args = ap.parse_args()

    Gst.init(None)
    # Looked up once here: PyGObject's lazy lookup of a flag from a streaming thread can fail.
    global PROBE_BUFFER  # noqa: PLW0603
    PROBE_BUFFER = Gst.PadProbeType.BUFFER
    pipeline = Gst.Pipeline.new("viewers")
    pipeline.set_state(Gst.State.PLAYING)
    loop = GLib.MainLoop()
    threading.Thread(target=loop.run, daemon=True).start()

    janus = JanusHttp(args.janus)
    janus.create_session()
    viewers = {}
    for i in range(args.viewers):
        v = Viewer(i, pipeline, janus, janus.attach())
        viewers[v.handle] = v

    def events():
        while True:
            try:
                batch = janus.poll()
            except Exception:  # noqa: BLE001 - a timed-out long-poll: poll again
                continue
            for ev in batch:
                v = viewers.get(ev.get("sender"))
                if v is None:
                    continue
                if ev.get("jsep", {}).get("type") == "offer":
                    v.on_offer(ev["jsep"]["sdp"])
                err = ev.get("plugindata", {}).get("data", {}).get("error")
                if err:
                    v.error = err

    threading.Thread(target=events, daemon=True).start()
    # A few at a time, as a room of people would open the page: not all offers in one burst.
    for v in viewers.values():
        v.watch(args.mountpoint)
        time.sleep(0.05)

    deadline = time.monotonic() + args.ready_timeout
    while time.monotonic() < deadline and not all(v.frames > 5 for v in viewers.values()):
        time.sleep(0.2)
    print(json.dumps({
        "ready": True,
        "with_frames": sum(1 for v in viewers.values() if v.frames > 5),
        "viewers": len(viewers),
        "first_frame_s": sorted(v.first_frame_s for v in viewers.values()
                                if v.first_frame_s is not None),
        "errors": sorted({v.error for v in viewers.values() if v.error}),
        # Where the viewers without frames got stuck (ICE / DTLS), as webrtcbin says.
        "stuck": sorted(f"ice {v.webrtc.get_property('ice-connection-state').value_nick}, "
                        f"peer {v.webrtc.get_property('connection-state').value_nick}"
                        for v in viewers.values() if v.frames <= 5),
    }), flush=True)
    for line in sys.stdin:
        if line.strip() == "quit":
            break
        print(json.dumps({"frames": [v.frames for v in viewers.values()],
                          "t": time.monotonic()}), flush=True)
    pipeline.set_state(Gst.State.NULL)
    try:
        janus.post(f"/{janus.session}", {"janus": "destroy"})
    except Exception:  # noqa: BLE001 - Janus gone already: nothing to tidy
        pass


if __name__ == "__main__":
    main()
