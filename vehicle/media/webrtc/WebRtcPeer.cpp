#include "vehicle/media/webrtc/WebRtcPeer.hpp"

#include <gst/sdp/sdp.h>
#include <gst/webrtc/webrtc.h>

#include <stdexcept>

#include "vehicle/media/GstElements.hpp"
#include "vehicle/media/webrtc/IceAgent.hpp"

namespace scorpion::vehicle::media::webrtc {

namespace {

const char* state_name(GstWebRTCPeerConnectionState s) {
  switch (s) {
    case GST_WEBRTC_PEER_CONNECTION_STATE_NEW:
      return "new";
    case GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTING:
      return "connecting";
    case GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTED:
      return "connected";
    case GST_WEBRTC_PEER_CONNECTION_STATE_DISCONNECTED:
      return "disconnected";
    case GST_WEBRTC_PEER_CONNECTION_STATE_FAILED:
      return "failed";
    case GST_WEBRTC_PEER_CONNECTION_STATE_CLOSED:
      return "closed";
  }
  return "new";
}

}  // namespace

WebRtcPeer::WebRtcPeer(std::uint64_t id, PeerCallbacks callbacks)
    : id_(id), cb_(std::move(callbacks)) {}

std::shared_ptr<WebRtcPeer> WebRtcPeer::create(std::uint64_t id, GstElement* pipeline,
                                               const std::vector<std::string>& ice_addresses,
                                               PeerCallbacks callbacks) {
  std::shared_ptr<WebRtcPeer> p(new WebRtcPeer(id, std::move(callbacks)));
  // Ten frames of slack, then the oldest go: a stalled viewer costs its own picture only.
  GstElement* queue = GstElements::leaky_queue(10);
  GstElement* pay = GstElements::h264_payloader();
  GstElement* caps = GstElements::make(
      "capsfilter",
      {{"caps", "application/x-rtp,media=video,encoding-name=H264,payload=96,clock-rate=90000"}});
  // No stun-server/turn-server: a tethered vehicle has no internet and host candidates suffice.
  p->webrtc_ = GstElements::make("webrtcbin", {{"bundle-policy", "max-bundle"}});
  IceAgent::disable_tcp(p->webrtc_);
  IceAgent::add_local_addresses(p->webrtc_, ice_addresses);

  p->chain_ =
      std::make_unique<GstChain>(pipeline, std::vector<GstElement*>{queue, pay, caps, p->webrtc_});
  if (!gst_element_link_many(queue, pay, caps, nullptr)) {
    throw std::runtime_error("WebRTC peer: queue ! rtph264pay ! caps does not link");
  }
  GstPad* csrc = gst_element_get_static_pad(caps, "src");
  GstPad* wsink = gst_element_request_pad_simple(p->webrtc_, "sink_%u");
  if (wsink == nullptr || gst_pad_link(csrc, wsink) != GST_PAD_LINK_OK) {
    gst_object_unref(csrc);
    throw std::runtime_error("WebRTC peer: cannot link RTP into webrtcbin");
  }
  GstWebRTCRTPTransceiver* trans = nullptr;
  g_object_get(wsink, "transceiver", &trans, nullptr);
  if (trans != nullptr) {
    // The vehicle only sends: the browser answers recvonly, and no receive path is built.
    g_object_set(trans, "direction", GST_WEBRTC_RTP_TRANSCEIVER_DIRECTION_SENDONLY, nullptr);
    gst_object_unref(trans);
  }
  gst_pad_add_probe(csrc, GST_PAD_PROBE_TYPE_BUFFER, &WebRtcPeer::on_rtp, p.get(), nullptr);
  gst_object_unref(csrc);
  gst_object_unref(wsink);
  p->sink_pad_ = gst_element_get_static_pad(queue, "sink");
  return p;
}

WebRtcPeer::~WebRtcPeer() {
  if (sink_pad_ != nullptr) gst_object_unref(sink_pad_);
  // chain_ takes down whatever the fanout did not take over.
}

std::vector<GstElement*> WebRtcPeer::take_elements() {
  std::lock_guard lock(mutex_);
  return chain_->take();
}

gpointer WebRtcPeer::weak_data(const std::shared_ptr<WebRtcPeer>& self) {
  return new std::weak_ptr<WebRtcPeer>(self);
}

void WebRtcPeer::free_weak(gpointer data, GClosure*) {
  delete static_cast<std::weak_ptr<WebRtcPeer>*>(data);
}

void WebRtcPeer::free_weak_notify(gpointer data) {
  delete static_cast<std::weak_ptr<WebRtcPeer>*>(data);
}

std::shared_ptr<WebRtcPeer> WebRtcPeer::lock(gpointer data) {
  return static_cast<std::weak_ptr<WebRtcPeer>*>(data)->lock();
}

void WebRtcPeer::start() {
  auto self = shared_from_this();
  g_signal_connect_data(webrtc_, "on-negotiation-needed",
                        G_CALLBACK(&WebRtcPeer::on_negotiation_needed), weak_data(self),
                        &WebRtcPeer::free_weak, GConnectFlags{});
  g_signal_connect_data(webrtc_, "on-ice-candidate", G_CALLBACK(&WebRtcPeer::on_ice_candidate),
                        weak_data(self), &WebRtcPeer::free_weak, GConnectFlags{});
  g_signal_connect_data(webrtc_, "notify::connection-state",
                        G_CALLBACK(&WebRtcPeer::on_state_notify), weak_data(self),
                        &WebRtcPeer::free_weak, GConnectFlags{});
  chain_->sync_with_parent();
}

void WebRtcPeer::on_negotiation_needed(GstElement* webrtc, gpointer data) {
  auto self = lock(data);
  if (!self || !self->live()) return;
  GstPromise* p = gst_promise_new_with_change_func(&WebRtcPeer::on_offer_created, weak_data(self),
                                                   &WebRtcPeer::free_weak_notify);
  g_signal_emit_by_name(webrtc, "create-offer", nullptr, p);
}

void WebRtcPeer::on_offer_created(GstPromise* promise, gpointer data) {
  auto self = lock(data);
  if (!self || !self->live() || gst_promise_wait(promise) != GST_PROMISE_RESULT_REPLIED) {
    gst_promise_unref(promise);
    return;
  }
  const GstStructure* reply = gst_promise_get_reply(promise);
  GstWebRTCSessionDescription* offer = nullptr;
  if (reply != nullptr) {
    gst_structure_get(reply, "offer", GST_TYPE_WEBRTC_SESSION_DESCRIPTION, &offer, nullptr);
  }
  gst_promise_unref(promise);
  if (offer == nullptr) {
    if (self->cb_.on_error) self->cb_.on_error("webrtcbin could not create an offer");
    return;
  }
  g_signal_emit_by_name(self->webrtc_, "set-local-description", offer, nullptr);
  gchar* text = gst_sdp_message_as_text(offer->sdp);
  const std::string sdp = text;
  g_free(text);
  gst_webrtc_session_description_free(offer);
  if (self->live() && self->cb_.on_sdp) self->cb_.on_sdp("offer", sdp);
}

void WebRtcPeer::on_ice_candidate(GstElement*, guint mline, gchar* candidate, gpointer data) {
  auto self = lock(data);
  if (!self || !self->live() || !self->cb_.on_ice) return;
  self->cb_.on_ice(mline, candidate);
}

void WebRtcPeer::on_state_notify(GObject*, GParamSpec*, gpointer data) {
  auto self = lock(data);
  if (!self || !self->live() || !self->cb_.on_state) return;
  self->cb_.on_state(self->state());
}

std::string WebRtcPeer::state() const {
  GstWebRTCPeerConnectionState s = GST_WEBRTC_PEER_CONNECTION_STATE_NEW;
  g_object_get(webrtc_, "connection-state", &s, nullptr);
  return state_name(s);
}

bool WebRtcPeer::set_remote_answer(const std::string& sdp, std::string& error) {
  GstSDPMessage* msg = nullptr;
  gst_sdp_message_new(&msg);
  if (gst_sdp_message_parse_buffer(reinterpret_cast<const guint8*>(sdp.data()),
                                   static_cast<guint>(sdp.size()), msg) != GST_SDP_OK ||
      gst_sdp_message_medias_len(msg) == 0) {
    gst_sdp_message_free(msg);
    error = "field 'sdp.sdp' is not an SDP answer with a video section";
    return false;
  }
  GstWebRTCSessionDescription* desc =
      gst_webrtc_session_description_new(GST_WEBRTC_SDP_TYPE_ANSWER, msg);
  GstPromise* p = gst_promise_new_with_change_func(
      &WebRtcPeer::on_remote_set, weak_data(shared_from_this()), &WebRtcPeer::free_weak_notify);
  g_signal_emit_by_name(webrtc_, "set-remote-description", desc, p);
  gst_webrtc_session_description_free(desc);
  return true;
}

void WebRtcPeer::on_remote_set(GstPromise* promise, gpointer data) {
  auto self = lock(data);
  const GstStructure* reply = gst_promise_wait(promise) == GST_PROMISE_RESULT_REPLIED
                                  ? gst_promise_get_reply(promise)
                                  : nullptr;
  GError* err = nullptr;
  if (reply != nullptr && gst_structure_has_field(reply, "error")) {
    gst_structure_get(reply, "error", G_TYPE_ERROR, &err, nullptr);
  }
  if (err != nullptr) {
    if (self && self->live() && self->cb_.on_error) {
      self->cb_.on_error(std::string("the answer was refused: ") + err->message);
    }
    g_error_free(err);
  }
  gst_promise_unref(promise);
}

bool WebRtcPeer::add_remote_candidate(unsigned mline, const std::string& candidate,
                                      std::string& error) {
  if (candidate.empty()) return true;  // end of candidates: nothing to add
  if (candidate.rfind("candidate:", 0) != 0 && candidate.rfind("a=candidate:", 0) != 0) {
    error = "field 'candidate' must start with 'candidate:' (an RTCIceCandidate.candidate)";
    return false;
  }
  g_signal_emit_by_name(webrtc_, "add-ice-candidate", mline, candidate.c_str());
  return true;
}

GstPadProbeReturn WebRtcPeer::on_rtp(GstPad*, GstPadProbeInfo* info, gpointer data) {
  auto* me = static_cast<WebRtcPeer*>(data);
  if (GstBuffer* b = GST_PAD_PROBE_INFO_BUFFER(info)) {
    me->rtp_bytes_.fetch_add(gst_buffer_get_size(b));
    me->rtp_packets_.fetch_add(1);
  }
  return GST_PAD_PROBE_OK;
}

std::int64_t WebRtcPeer::stats_bytes_sent() const {
  GstPromise* p = gst_promise_new();
  g_signal_emit_by_name(webrtc_, "get-stats", nullptr, p);
  std::int64_t bytes = -1;
  if (gst_promise_wait(p) == GST_PROMISE_RESULT_REPLIED) {
    const GstStructure* s = gst_promise_get_reply(p);
    const int n = s != nullptr ? gst_structure_n_fields(s) : 0;
    for (int i = 0; i < n; ++i) {
      const GValue* v = gst_structure_get_value(s, gst_structure_nth_field_name(s, i));
      if (!GST_VALUE_HOLDS_STRUCTURE(v)) continue;
      const GstStructure* st = gst_value_get_structure(v);
      GstWebRTCStatsType type{};
      guint64 sent = 0;
      if (gst_structure_get(st, "type", GST_TYPE_WEBRTC_STATS_TYPE, &type, nullptr) &&
          type == GST_WEBRTC_STATS_OUTBOUND_RTP &&
          gst_structure_get_uint64(st, "bytes-sent", &sent)) {
        bytes = std::max<std::int64_t>(bytes, 0) + static_cast<std::int64_t>(sent);
      }
    }
  }
  gst_promise_unref(p);
  return bytes;
}

}  // namespace scorpion::vehicle::media::webrtc
