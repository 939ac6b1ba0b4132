#include "viz/video.h"

#include "engine/atomic_file.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <unistd.h>

namespace agewalk {

namespace {

// The extension of a path's last component, with its dot ("" if none).
std::string extension_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  return dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
}

// Beside the file written (a link's target), with the extension of the name given, which chose the codec and
// tells OpenCV the container.
std::string temporary_for(const std::string& target, const std::string& given) {
  const std::string ext = extension_of(target);
  return target.substr(0, target.size() - ext.size()) + ".tmp." + std::to_string(::getpid()) + extension_of(given);
}

bool ends_with(const std::string& s, const char* tail) {
  const std::size_t n = std::strlen(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

// A GStreamer pipeline from OpenCV's frames (BGR) to an MP4 file, the path quoted for its parser.
std::string gstreamer_pipeline(const std::string& file) {
  std::string quoted;
  for (char c : file) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  // ultrafast, with adaptive quantisation and deblocking back on (without them the flat sky and ground and
  // the thin grid lines block up); quality from the constant-quality factor 20, the bitrate only a ceiling
  // (x264enc's default of 2 Mbit/s would blur the charts' text at 1080p). One encoder thread: the
  // renderer needs the other core.
  return "appsrc ! videoconvert ! video/x-raw,format=I420 ! x264enc speed-preset=ultrafast pass=qual quantizer=20 "
         "threads=1 bitrate=40000 option-string=aq-mode=1:deblock=0,0 key-int-max=60 ! video/x-h264,profile=high ! mp4mux ! filesink "
         "location=\"" + quoted + "\"";
}

}  // namespace

void prefer_rendering_beside_encoding() {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  ::setenv("LP_NUM_THREADS", std::to_string(std::min(16u, cores + 2)).c_str(), 0);  // 0: the user's value stays
}

VideoProbe probe_video(const std::string& path) {
  VideoProbe p;
  cv::VideoCapture cap(path);
  if (!cap.isOpened()) return p;
  p.width = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH));
  p.height = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
  p.fps = cap.get(cv::CAP_PROP_FPS);
  cv::Mat frame;
  while (cap.read(frame)) ++p.frames;
  return p;
}

namespace {

// A session's renderer as a frame source.
class RendererSource : public FrameSource {
 public:
  explicit RendererSource(Renderer& r) : r_(r) {}
  int width() const override { return r_.width(); }
  int height() const override { return r_.height(); }
  void draw(double t) override { r_.draw(t); }
  const std::vector<unsigned char>& grab_rgb() override { return r_.grab_rgb(); }

 private:
  Renderer& r_;
};

}  // namespace

VideoReport write_video(Renderer& r, const StudyResult& study, const std::string& path, const VideoOptions& o,
                        const std::function<bool(int, int)>& progress) {
  RendererSource source(r);
  return write_video(source, study_duration(study), path, o, progress);
}

VideoReport write_video(FrameSource& r, double clock_s, const std::string& path, const VideoOptions& o,
                        const std::function<bool(int, int)>& progress) {
  VideoReport rep;
  rep.path = path;
  rep.width = r.width();
  rep.height = r.height();
  if (rep.width % 2 || rep.height % 2) throw WriteError(path + ": the video size must be even, got " +
                                                        std::to_string(rep.width) + "x" + std::to_string(rep.height));
  const double clock = o.duration > 0 ? o.duration : clock_s;
  const double speed = o.playback_speed > 0 ? o.playback_speed : 1.0;
  const int frames = std::max(1, static_cast<int>(std::lround(clock / speed * o.fps)));
  // Through a link to the file it names; a device or a folder under the name is refused.
  std::string target = write_target(path);
  std::string tmp = temporary_for(target, path);
  cv::VideoWriter writer;
  rep.codec = "h264";
  const cv::Size size(rep.width, rep.height);
  // H.264 through GStreamer's x264 at its "ultrafast" preset when OpenCV has that backend and the
  // plugins are there (FFmpeg through OpenCV always encodes at x264's slower "medium" preset), else
  // through FFmpeg (fourcc avc1).
  std::string lower = path;  // "X.MP4" is an MP4 too
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!std::getenv("AGEWALK_NO_GSTREAMER") && ends_with(lower, ".mp4")) {
    writer.open(gstreamer_pipeline(tmp), cv::CAP_GSTREAMER, 0, o.fps, size, true);
    if (writer.isOpened()) rep.codec = "h264 (x264 ultrafast, GStreamer)";
  }
  if (ends_with(lower, ".avi")) {
    // *.avi is Motion-JPEG, as the options say: every frame a picture, for editors that cut anywhere.
    rep.codec = "mjpeg";
    writer.open(tmp, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.fps, size, true);
    if (!writer.isOpened()) throw WriteError(path + ": cannot open a Motion-JPEG video writer");
  }
  if (!writer.isOpened()) writer.open(tmp, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), o.fps, size, true);
  if (!writer.isOpened()) {
    // No H.264 encoder: Motion-JPEG in AVI beside the requested name.
    std::fprintf(stderr, "agewalk: H.264 is not available here; writing Motion-JPEG (AVI) instead\n");
    rep.codec = "mjpeg";
    rep.path = path.substr(0, path.find_last_of('.')) + ".avi";
    target = write_target(rep.path);
    tmp = temporary_for(target, rep.path);
    writer.open(tmp, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.fps, size, true);
    if (!writer.isOpened()) throw WriteError(path + ": cannot open a video writer (neither H.264 nor MJPG)");
  }
  const TemporaryFileMark marker(tmp);  // Ctrl-C removes it
  const auto start = std::chrono::steady_clock::now();
  // Rendering (this thread, which owns the OpenGL context) overlaps encoding (a second thread): frames
  // pass through a queue of at most three.
  std::mutex m;
  std::condition_variable changed;
  std::deque<std::vector<unsigned char>> queue;
  bool done = false;
  std::thread encoder([&] {
    for (;;) {
      std::vector<unsigned char> rgb, bgr;
      {
        std::unique_lock<std::mutex> lock(m);
        changed.wait(lock, [&] { return !queue.empty() || done; });
        if (queue.empty()) return;
        rgb = std::move(queue.front());
        queue.pop_front();
      }
      changed.notify_all();
      rgb_to_bgr(rgb, rep.width, rep.height, bgr);  // here, off the rendering thread
      writer.write(cv::Mat(rep.height, rep.width, CV_8UC3, bgr.data()));
    }
  });
  auto finish = [&] {
    {
      std::lock_guard<std::mutex> lock(m);
      done = true;
    }
    changed.notify_all();
    encoder.join();
    writer.release();
  };
  for (int k = 0; k < frames; ++k) {
    r.draw(k / o.fps * speed);
    const std::vector<unsigned char>& rgb = r.grab_rgb();
    if (rgb.size() != static_cast<std::size_t>(rep.width) * static_cast<std::size_t>(rep.height) * 3) {
      finish();
      ::unlink(tmp.c_str());
      throw WriteError(path + ": a frame came out at the wrong size; nothing was written");
    }
    {
      std::unique_lock<std::mutex> lock(m);
      changed.wait(lock, [&] { return queue.size() < 3; });
      queue.push_back(rgb);
    }
    changed.notify_all();
    if (progress && !progress(k + 1, frames)) {
      finish();
      ::unlink(tmp.c_str());
      throw WriteError(path + ": cancelled; nothing was written");
    }
  }
  finish();
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rep.render_fps = frames / std::max(rep.seconds, 1e-9);
  // OpenCV drops frames silently: count them before the file takes its name.
  const VideoProbe probe = probe_video(tmp);
  if (probe.frames != frames || probe.width != rep.width || probe.height != rep.height) {
    ::unlink(tmp.c_str());
    throw WriteError(path + ": the encoder wrote " + std::to_string(probe.frames) + " of " + std::to_string(frames) +
                     " frames; nothing was kept");
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw WriteError(rep.path + ": cannot rename the finished video into place");
  }
  rep.frames = frames;
  return rep;
}

}  // namespace agewalk
