// Temporary-name-and-rename output handling.
#include "common/atomic_output.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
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
  if (OutputTransaction* t = OutputTransaction::Current()) {
    t->Adopt(temp_path_, final_path_);
    committed_ = true;
    return;
  }
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec) throw InputError(final_path_ + ": cannot rename finished output from '" + temp_path_ + "': " + ec.message());
  committed_ = true;
}

namespace {
thread_local OutputTransaction* current_transaction = nullptr;

// Whether the run that wrote a temporary file is gone: no process has its pid, or the process
// that has it now started after the file was last written (pids wrap: 32768 on these machines).
bool WriterIsGone(long pid, const std::filesystem::path& file) {
  if (::kill(static_cast<pid_t>(pid), 0) != 0) return errno == ESRCH;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat"), proc_stat("/proc/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return false;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k) {
  }  // field 22: start time in clock ticks after boot
  long long boot_s = -1;
  for (std::string key; proc_stat >> key;) {
    if (key == "btime") {
      proc_stat >> boot_s;
      break;
    }
  }
  if (boot_s < 0 || field.empty()) return false;
  const double started_s = static_cast<double>(boot_s) + std::stod(field) / static_cast<double>(::sysconf(_SC_CLK_TCK));
  struct stat st;
  if (::stat(file.c_str(), &st) != 0) return false;
  return started_s > static_cast<double>(st.st_mtime) + 1.0;
}

void Rename(const std::string& from, const std::string& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) throw InputError(to + ": cannot rename finished output from '" + from + "': " + ec.message());
}
}  // namespace

OutputTransaction::OutputTransaction(std::string primary) : primary_(std::move(primary)), outer_(current_transaction) {
  current_transaction = this;
}

OutputTransaction::~OutputTransaction() {
  current_transaction = outer_;
  if (!committed_) {
    for (const auto& [temp, final_path] : files_) std::remove(temp.c_str());
  }
}

OutputTransaction* OutputTransaction::Current() { return current_transaction; }

void OutputTransaction::Adopt(const std::string& temp_path, const std::string& final_path) {
  files_.emplace_back(temp_path, final_path);
}

void OutputTransaction::Commit() {
  current_transaction = outer_;
  committed_ = true;  // from here on a failure leaves what is renamed; the primary goes last
  const std::pair<std::string, std::string>* primary = nullptr;
  for (const auto& f : files_) {
    if (f.second == primary_) {
      primary = &f;
    } else {
      Rename(f.first, f.second);
    }
  }
  if (primary) Rename(primary->first, primary->second);
}

void RemoveStaleOutput(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": is a directory; give an output file name (for example " +
                     (std::filesystem::path(path) / "out.h5").string() + ")");
  }
  std::filesystem::remove(path, ec);
  // Temporary files of killed runs: `<name>.partial-<pid>` whose process is gone.
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
  const std::string prefix = p.filename().string() + ".partial-";
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    if (pid != ::getpid() && WriterIsGone(pid, it->path())) {
      std::error_code ignored;
      std::filesystem::remove(it->path(), ignored);
    }
  }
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
