#pragma once
#include <cstdio>
#include <string>

#include "lf/runtime/session.h"

namespace lf {

/// Writes every dispatched (input, output) to a JSON-lines file. Records are gathered in memory
/// and handed to the system kRecordsPerWrite at a time in one write, and at the end, so a process
/// killed at any moment leaves whole records only: at most the last kRecordsPerWrite - 1 missing
/// (about 0.3 s of a scan), never a record cut mid-line.
class EventLogWriter final : public EventSink {
 public:
  static constexpr std::uint64_t kRecordsPerWrite = 256;

  explicit EventLogWriter(const std::string& path);
  /// Writes what is gathered; errors are swallowed here, call flush() to see them.
  ~EventLogWriter() override;
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;
  void record(const Input& input, const Output& output) override;
  /// Writes the gathered records now. Throws std::runtime_error naming the file on failure.
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string pending_;  ///< whole records not yet written
  std::uint64_t index_ = 0;
};

}  // namespace lf
