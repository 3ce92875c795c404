#pragma once
// The operator's console: an HTTP server (GNU libmicrohttpd) with the page, a
// JSON API and the live camera overlay as MJPEG (ui/README.md lists the
// endpoints and the limits that keep slow or hostile clients from holding it).
//
// Threading: the publish* calls come from the control loop and never block
// it: they copy under a short mutex and return; JSON is built and JPEGs are
// encoded on the server's, a worker's or the encoder's threads. One thread
// reads every connection and never waits for the app: onStop runs on a
// worker of its own, onGoal and onStart on another; the request's reply is
// sent when the callback has returned.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>

#include "ui/console_data.hpp"

namespace cp::ui {

struct ConsoleOptions {
  std::string host = "127.0.0.1";
  int port = 0;       ///< 0: any free port (url() tells which)
  std::string token;  ///< required when host is not a loopback address
  int max_streams = 8;      ///< concurrent /video.mjpg viewers; more get 503
  /// Open connections in all and from one client address. Past a cap the
  /// connection that has waited longest without sending a complete request
  /// is closed to make room (else one whose reply has been stuck for over
  /// 1 s; only when every other one is being answered is the new one
  /// closed), so a fresh request gets in however many clients trickle.
  int max_connections = 128;
  int max_connections_per_client = 64;
  /// s a connection has to send a whole request (head and body), counted
  /// from its connect or from the end of its previous reply; then it is closed.
  double request_timeout = 5.0;
  /// s a client has to take a whole reply (the video excepted), from when it
  /// was ready; then the connection is closed. A reply stuck for over 1 s
  /// may be closed to make room when a cap is reached and nothing waits.
  double reply_timeout = 30.0;
  /// s without any traffic (e.g. a viewer that stopped reading) before a
  /// connection is closed.
  double idle_timeout = 15.0;
  /// Bytes of a request body at most (the API's bodies are < 1 KB); a longer
  /// Content-Length is refused with 413 before any of it is read.
  std::size_t max_body_bytes = 64 * 1024;
  /// Bytes of memory per connection; the request head (request line and
  /// headers) must fit in it with a little to spare (32 KB: heads up to
  /// 32.0 KB pass, 32.7 KB get 431, in between the connection is closed).
  std::size_t connection_memory = 32 * 1024;
  std::size_t history_capacity = 6000;  ///< ticks kept for /api/history
  int jpeg_quality = 80;
  /// Frames per second per viewer at most: a console needs no more, and
  /// every viewer decodes each frame (5 laptops at camera rate add up).
  double max_video_fps = 15.0;
};

/// A goal request's answer: nullopt accepts it, a message refuses it (400).
using GoalHandler = std::function<std::optional<std::string>(double x, double y)>;

class ConsoleServer {
 public:
  /// Throws cp::InputError (naming --ui-token) when host is not a loopback
  /// address and no token is given.
  explicit ConsoleServer(ConsoleOptions options);
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  // Set the callbacks before start(). Without onGoal, goals are refused (409).
  void onGoal(GoalHandler handler);
  void onStart(std::function<void()> handler);
  void onStop(std::function<void()> handler);

  /// Binds and serves; throws cp::RuntimeFault when the port cannot be bound.
  void start();
  /// Ends every stream and joins the server threads; idempotent.
  void stop();
  /// For the end of a session, before stop(): when a page polled /api/state
  /// within the last 2 s, keeps serving for `seconds` more, so that every
  /// open page (each polls every 100 ms) shows how the session ended
  /// (stopped, the summary); returns at once when no page is polling.
  void lingerForPages(double seconds);
  /// http://HOST:PORT/ once started.
  std::string url() const;
  int port() const;
  /// True from the moment a POST /api/stop passed the access checks, before
  /// onStop runs: lock-free, for the app's control loop to read every tick.
  bool stopRequested() const;

  // Data in, from the control loop.
  void setScene(const SceneInfo& scene);
  void publishTick(const TickInfo& tick);
  /// BGR overlay; newest frame wins, encoded off the caller's thread.
  void publishFrame(const cv::Mat& overlay_bgr);
  /// The summary the push wrote (summary.json), shown as the end message.
  void publishEnd(const nlohmann::json& summary);
  /// A warning for the log panel; the last kLogLines are kept.
  void publishLog(const LogLine& line);
  static constexpr std::size_t kLogLines = 200;
  /// For runs that start on their own (no --hold): the page then shows
  /// "started" without a Start click.
  void markStarted();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::ui
