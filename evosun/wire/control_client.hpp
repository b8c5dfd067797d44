#pragma once
// The operator's side of isee.control (isee status, isee ctl, isee dashboard): one REQ socket to a
// running evosun's --control endpoint, optionally CURVE-secured. A REQ socket whose reply never
// comes is unusable, so ask() opens a fresh one per request.
#include <chrono>
#include <string>

#include "common/curve_keys.hpp"
#include "proto/farm.pb.h"

namespace evosun {

inline constexpr unsigned kControlMajor = 1, kControlMinor = 1;

class ControlClient {
 public:
  // `security` from isee::curve::load_client_security (disabled: plaintext).
  ControlClient(std::string endpoint, isee::curve::ClientSecurity security, std::chrono::milliseconds timeout);
  ~ControlClient();
  ControlClient(const ControlClient&) = delete;
  ControlClient& operator=(const ControlClient&) = delete;

  // Sends one request and waits for its reply. Throws isee::InputError when no answer comes in
  // time, when the answer is not an isee.control reply, or when the server refuses (its text).
  isee::farm::v1::ControlReply ask(isee::farm::v1::ControlRequest::Command command);

  const std::string& endpoint() const { return endpoint_; }

 private:
  struct Impl;
  std::string endpoint_;
  isee::curve::ClientSecurity security_;
  std::chrono::milliseconds timeout_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evosun
