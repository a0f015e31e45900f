// Temporary-name-and-rename output handling.
#include "common/atomic_output.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "common/error.h"

namespace flexstress {

AtomicOutput::AtomicOutput(std::string final_path)
    : final_path_(std::move(final_path)),
      temp_path_(final_path_ + ".partial-" + std::to_string(::getpid())) {
  RemoveStaleOutput(final_path_);
  const auto parent = std::filesystem::path(final_path_).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) throw InputError(final_path_ + ": cannot create directory '" + parent.string() + "': " + ec.message());
  }
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicOutput::Commit() {
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec) throw InputError(final_path_ + ": cannot rename finished output from '" + temp_path_ + "': " + ec.message());
  committed_ = true;
}

void RemoveStaleOutput(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

}  // namespace flexstress

namespace flexstress {

void RequireDistinctOutput(const std::string& output, const std::vector<std::string>& inputs) {
  std::error_code ec;
  const auto out = std::filesystem::weakly_canonical(output, ec);
  for (const auto& in : inputs) {
    if (in.empty()) continue;
    if (std::filesystem::weakly_canonical(in, ec) == out) {
      throw InputError("output '" + output + "' is also an input; choose another output name");
    }
  }
}

}  // namespace flexstress
