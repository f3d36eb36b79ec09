#include "lf/log/event_log_writer.h"

#include <stdexcept>

#include "lf/log/event_format.h"

namespace lf {

EventLogWriter::EventLogWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ": cannot open the event log for writing");
}

EventLogWriter::~EventLogWriter() {
  if (file_) std::fclose(file_);
}

void EventLogWriter::record(const Input& input, const Output& output) {
  const std::string line = to_json_record(index_++, input, output) + "\n";
  bool ok = std::fwrite(line.data(), 1, line.size(), file_) == line.size();
  // Flushing every record costs a system call each; every 256 keeps a crash's loss small.
  if (ok && index_ % 256 == 0) ok = std::fflush(file_) == 0;
  if (!ok) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace lf
