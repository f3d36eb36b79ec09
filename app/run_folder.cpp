#include "run_folder.h"

#include <stdexcept>

namespace lf::app {

RunFolder::RunFolder(std::filesystem::path final_path)
    : final_(std::move(final_path)), work_(final_.string() + ".partial") {
  std::error_code ec;
  std::filesystem::remove_all(work_, ec);
  std::filesystem::create_directories(work_, ec);
  if (ec) throw std::runtime_error(work_.string() + ": cannot create the run folder: " + ec.message());
}

RunFolder::~RunFolder() = default;  // an uncommitted folder keeps its .partial name on purpose

void RunFolder::commit() {
  std::error_code ec;
  std::filesystem::remove_all(final_, ec);
  std::filesystem::rename(work_, final_, ec);
  if (ec) throw std::runtime_error(final_.string() + ": cannot finish the run folder: " + ec.message());
  committed_ = true;
}

}  // namespace lf::app
