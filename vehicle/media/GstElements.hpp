#pragma once

#include <gst/gst.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace scorpion::vehicle::media {

// The one way elements are built, for the cameras' source chains and every branch: a missing
// plugin is a start-up error that names the Debian package to install, never a null pointer
// found later, and a property the element lacks is named with its value.
class GstElements {
 public:
  using Props = std::initializer_list<std::pair<const char*, const char*>>;
  using PropList = std::vector<std::pair<std::string, std::string>>;
  // Makes a factory's element and sets properties from strings (enums and flags by nick, caps
  // from their text).
  static GstElement* make(const char* factory, Props props = {});
  // The same with run-time properties and an element name (empty: GStreamer picks one).
  static GstElement* make(const std::string& factory, const PropList& props,
                          const std::string& name);
  // A queue that keeps at most max_buffers and drops the oldest beyond: it gives a branch its
  // own streaming thread, and whatever is slow behind it drops frames there, never upstream.
  static GstElement* leaky_queue(int max_buffers);
  // The H.264 RTP payloader every viewer path uses (WebRTC peers, the topside Janus): pt 96,
  // packetization-mode 1, SPS/PPS before every IDR so any keyframe starts a decoder, STAP-A
  // without waiting for the next frame, timestamps from the buffers' running time.
  static GstElement* h264_payloader();
  // An appsink that keeps only the newest sample (no clock sync, no preroll) and calls
  // on_sample(sink, user) on the streaming thread for each one.
  using OnSample = GstFlowReturn (*)(GstElement* sink, gpointer user);
  static GstElement* newest_sample_sink(OnSample on_sample, gpointer user);
  // The Debian package that ships a factory (for the error message).
  static std::string package_of(const std::string& factory);
  // gst_init once per process (safe to call from every constructor); throws when GStreamer
  // cannot start.
  static void ensure_init();
};

}  // namespace scorpion::vehicle::media
