#include "vehicle/media/GstElements.hpp"

#include <gst/app/gstappsink.h>

#include <mutex>
#include <set>
#include <stdexcept>

namespace scorpion::vehicle::media {

void GstElements::ensure_init() {
  static std::once_flag once;
  std::call_once(once, [] {
    GError* err = nullptr;
    if (gst_init_check(nullptr, nullptr, &err) == FALSE) {
      const std::string msg = err != nullptr ? err->message : "unknown error";
      if (err != nullptr) g_error_free(err);
      throw std::runtime_error("GStreamer cannot be initialised: " + msg +
                               " (run package-scripts/setup.sh)");
    }
  });
}

std::string GstElements::package_of(const std::string& factory) {
  static const std::set<std::string> good = {"rtph264pay", "matroskamux",  "v4l2src",
                                             "jpegenc",    "jpegdec",      "rtspsrc",
                                             "udpsrc",     "rtph264depay", "rtpjitterbuffer"};
  static const std::set<std::string> core = {"queue",    "tee",      "valve",
                                             "identity", "fakesink", "capsfilter"};
  if (factory == "x264enc") return "gstreamer1.0-plugins-ugly";
  if (factory == "webrtcbin") return "gstreamer1.0-plugins-bad and gstreamer1.0-nice";
  if (factory == "h264parse") return "gstreamer1.0-plugins-bad";
  if (factory == "avdec_h264") return "gstreamer1.0-libav";
  if (factory == "libcamerasrc") return "gstreamer1.0-libcamera";
  if (good.count(factory) != 0) return "gstreamer1.0-plugins-good";
  if (core.count(factory) != 0) return "libgstreamer1.0-0";
  return "gstreamer1.0-plugins-base";
}

GstElement* GstElements::leaky_queue(int max_buffers) {
  return make("queue", {{"leaky", "downstream"},
                        {"max-size-buffers", std::to_string(max_buffers).c_str()},
                        {"max-size-bytes", "0"},
                        {"max-size-time", "0"}});
}

GstElement* GstElements::h264_payloader() {
  return make("rtph264pay", {{"config-interval", "-1"},
                             {"pt", "96"},
                             {"mtu", "1200"},
                             {"aggregate-mode", "zero-latency"},
                             {"timestamp-offset", "0"}});
}

GstElement* GstElements::newest_sample_sink(OnSample on_sample, gpointer user) {
  GstElement* sink = make("appsink", {{"drop", "true"},
                                      {"max-buffers", "1"},
                                      {"sync", "false"},
                                      {"async", "false"},
                                      {"emit-signals", "false"}});
  GstAppSinkCallbacks cb{};
  // GstAppSink* and GstElement* point at the same object (the app sink is an element).
  cb.new_sample = reinterpret_cast<GstFlowReturn (*)(GstAppSink*, gpointer)>(on_sample);
  gst_app_sink_set_callbacks(GST_APP_SINK(sink), &cb, user, nullptr);
  return sink;
}

GstElement* GstElements::make(const char* factory, Props props) {
  PropList list;
  for (const auto& [name, value] : props) list.emplace_back(name, value);
  return make(factory, list, "");
}

GstElement* GstElements::make(const std::string& factory, const PropList& props,
                              const std::string& name) {
  ensure_init();
  GstElement* e = gst_element_factory_make(factory.c_str(), name.empty() ? nullptr : name.c_str());
  if (e == nullptr) {
    throw std::runtime_error("GStreamer element '" + factory + "' is missing: apt-get install " +
                             package_of(factory));
  }
  for (const auto& [key, value] : props) {
    if (g_object_class_find_property(G_OBJECT_GET_CLASS(e), key.c_str()) == nullptr) {
      gst_object_unref(e);
      throw std::runtime_error("GStreamer element '" + factory + "' has no property '" + key +
                               "' (GStreamer 1.22 or newer is needed)");
    }
    gst_util_set_object_arg(G_OBJECT(e), key.c_str(), value.c_str());
  }
  return e;
}

}  // namespace scorpion::vehicle::media
