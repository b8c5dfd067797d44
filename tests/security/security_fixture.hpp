#pragma once
// Shared pieces of the security tests: a scratch directory with key pairs, a capture of the log,
// and a one-shot DEALER client that is plaintext or CURVE with any keys.
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "common/curve_guard.hpp"
#include "common/curve_keys.hpp"
#include "tests/wait_until.hpp"

namespace sectest {

namespace fs = std::filesystem;
namespace curve = isee::curve;

class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : path_(fs::temp_directory_path() / ("isee-security-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& f) const { return path_ / f; }

 private:
  fs::path path_;
};

// Routes the default logger into a buffer for the life of the capture.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(512)), previous_(spdlog::default_logger()) {
    auto logger = std::make_shared<spdlog::logger>("capture", sink_);
    logger->set_level(spdlog::level::debug);
    spdlog::set_default_logger(logger);
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }

  bool contains(const std::string& text) const {
    for (const auto& line : sink_->last_formatted())
      if (line.find(text) != std::string::npos) return true;
    return false;
  }
  // Waits (up to `timeout`) until a line holds every one of `texts`.
  bool wait_for(std::initializer_list<std::string> texts,
                std::chrono::milliseconds timeout = std::chrono::seconds(30)) const {
    return wait_for_any({std::vector<std::string>(texts)}, timeout);
  }
  // A line with all texts of any one alternative.
  bool wait_for_any(const std::vector<std::vector<std::string>>& alternatives,
                    std::chrono::milliseconds timeout = std::chrono::seconds(30)) const {
    const bool seen = testwait::wait_until(
        [&] {
          for (const auto& line : sink_->last_formatted())
            for (const auto& texts : alternatives) {
              bool all = true;
              for (const auto& t : texts) all = all && line.find(t) != std::string::npos;
              if (all) return true;
            }
          return false;
        },
        timeout);
    if (!seen) std::fprintf(stderr, "log without the expected line:\n%s\n", text().c_str());  // for the failure report
    return seen;
  }
  std::size_t count(const std::string& text) const {
    std::size_t n = 0;
    for (const auto& line : sink_->last_formatted()) n += line.find(text) != std::string::npos;
    return n;
  }
  std::string text() const {
    std::string all;
    for (const auto& line : sink_->last_formatted()) all += line;
    return all;
  }

 private:
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
  std::shared_ptr<spdlog::logger> previous_;
};

// The security of a server whose own pair is `server` and that admits `clients`.
inline curve::ServerSecurity server_security(const curve::KeyPair& server,
                                             std::initializer_list<curve::KeyPair> clients) {
  curve::ServerSecurity s;
  s.keys = server;
  for (const auto& c : clients) s.allowed.emplace(c.public_key, "client");
  return s;
}

inline curve::ClientSecurity client_security(const std::string& server_public, const curve::KeyPair& own) {
  return {server_public, own};
}

// Sends `payload` once from a fresh DEALER (CURVE if `security` is enabled) and waits for one
// reply; nullopt if none came within `timeout`.
inline std::optional<std::string> round_trip(const std::string& endpoint, const std::string& payload,
                                             const curve::ClientSecurity& security = {},
                                             std::chrono::milliseconds timeout = std::chrono::milliseconds(3000)) {
  zmq::context_t ctx;
  zmq::socket_t dealer(ctx, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  curve::make_curve_client(dealer, security);
  dealer.connect(endpoint);
  dealer.send(zmq::buffer(payload), zmq::send_flags::none);
  zmq::pollitem_t item{dealer.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, timeout) == 0) return std::nullopt;
  zmq::message_t reply;
  (void)dealer.recv(reply, zmq::recv_flags::none);
  return reply.to_string();
}

}  // namespace sectest
