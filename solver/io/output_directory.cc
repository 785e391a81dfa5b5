#include "solver/io/output_directory.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "solver/error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/bounded_file.h"
#include "solver/io/json_writer.h"

namespace dirtrel {
namespace {

// The result files a run publishes as one set.
const char* const kSetFiles[] = {"solution.json", "trajectory.csv", "trajectory.png"};

bool Exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

// Size and 64-bit FNV-1a hash of a file, as "<bytes>:<hex>"; "" if it cannot be read.
std::string Fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t hash = 14695981039346656037ull, bytes = 0;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash = (hash ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
    }
    bytes += static_cast<std::uint64_t>(in.gcount());
  }
  char text[64];
  std::snprintf(text, sizeof text, "%llu:%016llx", static_cast<unsigned long long>(bytes),
                static_cast<unsigned long long>(hash));
  return text;
}

std::string NewRunId() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
  char text[64];
  std::snprintf(text, sizeof text, "%llx-%x", static_cast<unsigned long long>(ns),
                static_cast<unsigned>(::getpid()));
  return text;
}

}  // namespace

OutputDirectory OutputDirectory::Open(const std::string& dir) {
  EnsureDirectory(dir);
  const std::string lock_path = dir + "/" + kOutputLockName;
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(dir + ": cannot write the output directory (" + std::strerror(errno) +
                     " creating " + lock_path + "); choose a writable --out");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) {
      throw InputError(dir + ": another dirtrel run is writing this output directory (it holds " +
                       lock_path + "); wait for it to finish, or give another --out");
    }
    throw InputError(dir + ": cannot lock " + lock_path + " (" + std::strerror(error) + ")");
  }
  OutputDirectory out(dir, fd, NewRunId());
  // Writable: a probe file, created and removed now rather than discovered after the solve.
  const std::string probe = dir + "/.dirtrel.probe." + std::to_string(::getpid());
  const int probe_fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (probe_fd < 0) {
    throw InputError(dir + ": cannot write the output directory (" + std::strerror(errno) +
                     "); choose a writable --out");
  }
  ::close(probe_fd);
  ::unlink(probe.c_str());
  // Stale temporaries of a killed run (atomic_file.h names them <name>.tmp.<pid>).
  if (DIR* d = ::opendir(dir.c_str())) {
    static const std::regex kTemporary(R"(.+\.tmp\.[0-9]+)");
    while (const dirent* entry = ::readdir(d)) {
      const std::string name = entry->d_name;
      if (std::regex_match(name, kTemporary) && ::unlink((dir + "/" + name).c_str()) == 0) {
        out.removed_.push_back(name);
      }
    }
    ::closedir(d);
  }
  return out;
}

OutputDirectory::OutputDirectory(OutputDirectory&& other) noexcept
    : dir_(std::move(other.dir_)),
      lock_fd_(other.lock_fd_),
      run_id_(std::move(other.run_id_)),
      removed_(std::move(other.removed_)) {
  other.lock_fd_ = -1;
}

OutputDirectory::~OutputDirectory() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

void OutputDirectory::BeginPublish() const {
  // From here until EndPublish the directory holds no manifest: a reader sees an incomplete
  // set, never a wrong one. An old plot this run may not replace goes too.
  ::unlink(Path(kOutputManifestName).c_str());
  ::unlink(Path("trajectory.png").c_str());
}

void OutputDirectory::EndPublish(const std::vector<std::string>& names) const {
  JsonWriter w;
  w.BeginObject();
  w.Key("format").String("dirtrel.outputs/1");
  w.Key("run_id").String(run_id_);
  w.Key("files").BeginObject();
  for (const std::string& name : names) {
    const std::string fingerprint = Fingerprint(Path(name));
    if (!fingerprint.empty()) w.Key(name).String(fingerprint);
  }
  w.EndObject();
  w.EndObject();
  WriteFileAtomically(Path(kOutputManifestName), w.str());
}

std::string CheckOutputSet(const std::string& dir) {
  if (!Exists(dir + "/" + kOutputLockName)) return "";  // not a result directory of a run
  const std::string manifest = dir + "/" + kOutputManifestName;
  const std::string again =
      ": a run was killed while it wrote its outputs, or is writing them now; solve again (or "
      "wait for that run)";
  if (!Exists(manifest)) return dir + ": the result files are not a complete set (no " +
                                std::string(kOutputManifestName) + ")" + again;
  // Read bounded (a manifest is a few hundred bytes), every field's type checked inside the
  // try: a damaged manifest is a message, not an escaping YAML exception.
  constexpr std::uintmax_t kMaxManifestBytes = 64 << 10;
  try {
    const YAML::Node root =
        YAML::Load(ReadBoundedFile(manifest, kMaxManifestBytes, "output manifest"));
    const YAML::Node files = root["files"];
    const std::string run_id = root["run_id"].as<std::string>();
    for (const char* name : kSetFiles) {
      const std::string path = dir + "/" + name;
      const bool listed = files.IsMap() && files[name].IsDefined();
      if (!listed && !Exists(path)) continue;
      if (!listed || files[name].as<std::string>() != Fingerprint(path)) {
        return path + " does not belong to run " + run_id + " (" + kOutputManifestName + ")" +
               again;
      }
    }
  } catch (const YAML::Exception& e) {
    return manifest + ": cannot be read (" + std::string(e.what()) + ")" + again;
  } catch (const InputError& e) {  // not a regular file, or too large
    return e.what() + again;
  }
  return "";
}

void RequireCompleteOutputSet(const std::string& solution_path) {
  const size_t slash = solution_path.find_last_of('/');
  const std::string name = slash == std::string::npos ? solution_path : solution_path.substr(slash + 1);
  if (name != "solution.json") return;
  const std::string problem =
      CheckOutputSet(slash == std::string::npos ? "." : solution_path.substr(0, slash));
  if (!problem.empty()) throw InputError(problem);
}

}  // namespace dirtrel
