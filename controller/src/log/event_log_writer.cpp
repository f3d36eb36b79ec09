#include "lf/log/event_log_writer.h"

#include <stdexcept>

#include "lf/log/event_format.h"

namespace lf {

EventLogWriter::EventLogWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ": cannot open the event log for writing");
  // No stdio buffer: its flushes would cut a record wherever the buffer happens to fill.
  std::setvbuf(file_, nullptr, _IONBF, 0);
}

EventLogWriter::~EventLogWriter() {
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; the records written so far are whole.
  }
  if (file_) std::fclose(file_);
}

void EventLogWriter::record(const Input& input, const Output& output) {
  pending_ += to_json_record(index_++, input, output);
  pending_ += '\n';
  if (index_ % kRecordsPerWrite == 0) flush();
}

void EventLogWriter::flush() {
  if (pending_.empty()) return;
  const bool ok = std::fwrite(pending_.data(), 1, pending_.size(), file_) == pending_.size();
  pending_.clear();
  if (!ok) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace lf
