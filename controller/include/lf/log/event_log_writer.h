#pragma once
#include <cstdio>
#include <string>

#include "lf/runtime/session.h"

namespace lf {

/// Writes every dispatched (input, output) to a JSON-lines file, flushed every 256 records and at
/// the end, so a crash loses at most the last few hundred milliseconds of a run.
class EventLogWriter final : public EventSink {
 public:
  explicit EventLogWriter(const std::string& path);
  ~EventLogWriter() override;
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;
  void record(const Input& input, const Output& output) override;

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::uint64_t index_ = 0;
};

}  // namespace lf
