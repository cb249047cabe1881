// valo-fuzz-target --target valo|fbx|image [--timeout-ms 5000] [--memory-mb 4096]
// Reads file paths from stdin, one a line, and reads each in a forked child: `valo` with
// readValo over the file's bytes, `fbx` with loadFbxScene (ufbx; what valo-native loads FBX
// with; no GL), `image` with decodeImage (stb_image behind the texture limits: PNG, JPEG,
// BMP, GIF, TGA). Writes one line per input to stdout, flushed as it comes:
//   <path> TAB <verdict> TAB <detail>
// verdict: ok | error:<CODE> (a ValoError) | exception (any other C++ exception) | crash (the
// child died of a signal) | hang (it ran past the timeout and was killed) | sanitizer (it
// exited with the sanitizer build's exit code; detail is the report's first error line).
// detail is one line (tabs and newlines made spaces) of at most 300 bytes. Exits 0 at the
// end of the input, 2 on bad usage.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "errors.h"
#include "fbx/assimp_scene.h"
#include "fbx/convert.h"
#ifdef VALO_FUZZ_SELF_TEST
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#endif
#include "format/valo_file.h"
#include "image/decode.h"
#ifdef VALO_SANITIZE
#include "lsan_suppressions.h"  // generated from native/sanitizer/lsan.supp
#endif

#ifdef VALO_SANITIZE
// Distinct exit codes tell a sanitizer report from the child's own exits. Leaks count (LSan
// runs at the child's exit). A single allocation over 4 GiB fails as std::bad_alloc, much as
// under the release build's address-space limit, rather than as a report (--memory-mb does
// not apply here: ASan reserves terabytes of shadow address space).
extern "C" __attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return "exitcode=86:detect_leaks=1:allocator_may_return_null=1:max_allocation_size_mb=4096:abort_on_error=0";
}
extern "C" __attribute__((visibility("default"), used)) const char* __ubsan_default_options() { return "halt_on_error=1:exitcode=87:print_stacktrace=1"; }
// native/sanitizer/lsan.supp, compiled in: leaks inside Assimp are not ours (the file says
// why); a leak in valo's own code is still reported (the valo-fuzz-target.Leak test).
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_suppressions() { return kValoLsanSuppressions; }
#endif

namespace {

constexpr int kAsanExit = 86;
constexpr int kUbsanExit = 87;
constexpr size_t kDetailMax = 300;

const char* kUsage =
    "usage: valo-fuzz-target --target valo|fbx|image [--timeout-ms 5000] [--memory-mb 4096]   (paths on stdin, one a line)\n"
    "       --memory-mb limits each child's address space (release build; the sanitizer build caps single allocations at 4 GiB)\n";

struct Options {
  std::string target;
  long timeoutMs = 5000;
  long memoryMb = 4096;
};

/** Length of the valid UTF-8 sequence at s[i], or 0. */
size_t utf8Length(const std::string& s, size_t i) {
  const auto b = [&](size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
  const unsigned c = b(i);
  const auto cont = [&](size_t k, unsigned lo = 0x80, unsigned hi = 0xbf) { return b(k) >= lo && b(k) <= hi; };
  if (c < 0x80) return 1;
  if (c >= 0xc2 && c <= 0xdf) return cont(i + 1) ? 2 : 0;
  if (c >= 0xe0 && c <= 0xef) return cont(i + 1, c == 0xe0 ? 0xa0 : 0x80, c == 0xed ? 0x9f : 0xbf) && cont(i + 2) ? 3 : 0;
  if (c >= 0xf0 && c <= 0xf4) return cont(i + 1, c == 0xf0 ? 0x90 : 0x80, c == 0xf4 ? 0x8f : 0xbf) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  return 0;
}

/**
 * One line: tabs, newlines and other control characters as spaces, bytes that are not UTF-8
 * as '?' (messages quote the damaged input); at most `max` bytes, cut between characters.
 */
std::string oneLine(std::string s, size_t max = kDetailMax) {
  for (size_t i = 0; i < s.size();) {
    const size_t n = utf8Length(s, i);
    if (n == 0) s[i++] = '?';
    else {
      if (n == 1 && (static_cast<unsigned char>(s[i]) < 0x20 || s[i] == 0x7f)) s[i] = ' ';
      i += n;
    }
  }
  if (s.size() > max) {
    size_t end = max;
    while (end > 0 && (static_cast<unsigned char>(s[end]) & 0xc0) == 0x80) --end;
    s.resize(end);
  }
  return s;
}

void writeAll(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

/** Opens a regular file for reading, or throws FILE_READ. */
int openRegular(const std::string& path) {
  if (path.empty()) throw valo::ValoError("FILE_READ", "(empty path): no file named.");
  // Non-blocking, so that a FIFO does not hold the open up; the fstat below refuses it.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw valo::ValoError("FILE_READ", path + ": cannot open the file (" + std::strerror(errno) + ").");
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    throw valo::ValoError("FILE_READ", path + ": not a regular file.");
  }
  return fd;
}

std::vector<std::uint8_t> readBytes(const std::string& path) {
  const int fd = openRegular(path);
  std::vector<std::uint8_t> bytes;
  std::uint8_t buffer[1 << 16];
  while (true) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) {
      const int e = errno;
      close(fd);
      throw valo::ValoError("FILE_READ", path + ": cannot read the file (" + std::strerror(e) + ").");
    }
    if (n == 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  close(fd);
  return bytes;
}

std::string summary(valo::Scene& scene) {
  long nodes = 0, meshes = 0, lights = 0, cameras = 0;
  long long triangles = 0;
  scene.traverse([&](valo::Node& n) {
    ++nodes;
    if (n.mesh) {
      ++meshes;
      for (const auto& s : n.mesh->submeshes) triangles += s.count / 3;
    }
    if (n.light) ++lights;
    if (n.camera) ++cameras;
    return true;
  });
  return std::to_string(nodes) + " nodes, " + std::to_string(meshes) + " meshes, " + std::to_string(triangles) + " triangles, " + std::to_string(lights) + " lights, " +
         std::to_string(cameras) + " cameras";
}

std::string base(const std::string& p) {
  const auto slash = p.find_last_of('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

#ifdef VALO_FUZZ_SELF_TEST
// Test-only targets (the valo_fuzz_selftest executable): each misbehaves in one way, so that
// ctest can check the verdicts. Never built into valo-fuzz-target.
volatile int sink;
std::string selfTest(const std::string& target) {
  if (target == "self-ok") return "fine";
  if (target == "self-throw") throw std::runtime_error("thrown on purpose");
  if (target == "self-segv") raise(SIGSEGV);
  if (target == "self-abort") std::abort();
  if (target == "self-hang")
    while (true) pause();
  if (target == "self-noisy") {
    // Far more than a pipe holds: a parent that reads only at the end would deadlock.
    const std::string line(1000, 'x');
    for (int i = 0; i < 20000; ++i) std::fprintf(stderr, "%s\n", line.c_str());
    return "noisy";
  }
  if (target == "self-heap-overflow") {
    std::vector<int> v(4);
    sink = v.data()[static_cast<size_t>(sink) + 4];
  }
  if (target == "self-ub") {
    int big = 2147483647 - sink;
    sink = big + 1;  // signed overflow
  }
  if (target == "self-leak") {
    static int* volatile leaked;
    leaked = new int[100];
    leaked = nullptr;
  }
  if (target == "self-assimp-leak") {
    // Assimp's FBX parser leaks its Element tree when it gives up half-way (an ASCII file
    // whose brace is never closed): sanitizer/lsan.supp suppresses that, so this ends `ok`.
    // Straight to Assimp: valo's own check (fbx/fbx_check.h) would refuse the file first.
    const char text[] = "FBXHeaderExtension: { A: 1 { }\n";
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFileFromMemory(text, sizeof text - 1, 0, "fbx");
    return s ? "Assimp read it" : std::string("Assimp refused it: ") + importer.GetErrorString();
  }
  return "no misbehaviour";
}
#endif

/** The child: one input, its verdict written to `resultFd`; exit() so that LSan checks for leaks. */
[[noreturn]] void child(const Options& o, const std::string& path, int resultFd, int errFd) {
  const int devnull = open("/dev/null", O_RDONLY);
  if (devnull >= 0) dup2(devnull, 0);
  // Anything the libraries print, on either stream, goes to the parent's stderr reader and
  // never into the verdict lines.
  dup2(errFd, 1);
  dup2(errFd, 2);
  if (devnull > 2) close(devnull);
  close(errFd);
#ifndef VALO_SANITIZE
  // Runaway allocations end as std::bad_alloc. (ASan reserves terabytes of shadow address
  // space, so the sanitizer build limits allocations through its options instead.)
  const rlim_t bytes = static_cast<rlim_t>(o.memoryMb) << 20;
  const struct rlimit limit {bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
#endif
  std::string verdict, detail;
  try {
    if (o.target == "valo") {
      const auto bytes = readBytes(path);
      auto scene = valo::readValo(bytes, base(path));
      detail = summary(*scene);
    } else if (o.target == "fbx") {
      close(openRegular(path));
      auto scene = valo::loadFbxScene(path);
      detail = summary(*scene);
    } else if (o.target == "image") {
      const auto bytes = readBytes(path);
      const auto image = valo::decodeImage(bytes.data(), bytes.size(), base(path));
      detail = std::to_string(image.width) + "x" + std::to_string(image.height);
    } else {
#ifdef VALO_FUZZ_SELF_TEST
      detail = selfTest(o.target);
#endif
    }
    verdict = "ok";
  } catch (const valo::ValoError& e) {
    verdict = "error:" + e.code();
    detail = e.what();
  } catch (const std::exception& e) {
    verdict = "exception";
    detail = e.what();
  } catch (...) {
    verdict = "exception";
    detail = "an exception that is not a std::exception";
  }
  writeAll(resultFd, verdict + "\t" + oneLine(detail) + "\n");
  close(resultFd);
  std::exit(0);
}

/** Finds the line of a sanitizer report that names the error, in any amount of stderr. */
struct ReportScanner {
  std::string line, report, first;
  void feed(const char* p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      if (p[i] == '\n') finish();
      else if (line.size() < 4096) line += p[i];
    }
  }
  void finish() {
    if (report.empty()) {
      const auto error = line.find("ERROR: ");
      if (error != std::string::npos && line.find("Sanitizer", error) != std::string::npos) report = line.substr(error);  // drops the "==pid==" prefix
      else if (line.find("runtime error:") != std::string::npos) report = line;
    }
    if (first.empty() && line.find_first_not_of(" \t\r") != std::string::npos) first = line;
    line.clear();
  }
};

std::string signalName(int sig) {
  const char* name = sigabbrev_np(sig);
  const char* what = strsignal(sig);
  return std::string(name ? std::string("SIG") + name : "signal " + std::to_string(sig)) + (what ? std::string(" (") + what + ")" : "");
}

std::pair<std::string, std::string> runOne(const Options& o, const std::string& path) {
  int result[2], err[2];
  if (pipe2(result, O_CLOEXEC) != 0) return {"exception", std::string("valo-fuzz-target: no pipe (") + std::strerror(errno) + ")"};
  if (pipe2(err, O_CLOEXEC) != 0) {
    close(result[0]);
    close(result[1]);
    return {"exception", std::string("valo-fuzz-target: no pipe (") + std::strerror(errno) + ")"};
  }
  std::fflush(nullptr);  // nothing buffered may be written twice by the child's exit()
  const pid_t pid = fork();
  if (pid == 0) {
    close(result[0]);
    close(err[0]);
    child(o, path, result[1], err[1]);
  }
  close(result[1]);
  close(err[1]);
  if (pid < 0) {
    close(result[0]);
    close(err[0]);
    return {"exception", std::string("valo-fuzz-target: fork failed (") + std::strerror(errno) + ")"};
  }

  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::milliseconds(o.timeoutMs);
  auto left = [&] { return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count(); };
  std::string verdictLine;
  ReportScanner scanner;
  bool hung = false;
  // Both pipes are drained as data comes, so a child that writes much to stderr never blocks.
  struct pollfd fds[2] = {{result[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  int openPipes = 2;
  while (openPipes > 0) {
    const long wait = left();
    if (wait <= 0) {
      hung = true;
      break;
    }
    const int ready = poll(fds, 2, static_cast<int>(std::min<long>(wait, 1000)));
    if (ready < 0 && errno != EINTR) break;
    for (auto& f : fds) {
      if (f.fd < 0 || !(f.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buffer[1 << 16];
      const ssize_t n = read(f.fd, buffer, sizeof buffer);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) {
        close(f.fd);
        f.fd = -1;
        --openPipes;
        continue;
      }
      if (f.fd == result[0]) {
        if (verdictLine.size() < 4096) verdictLine.append(buffer, static_cast<size_t>(std::min<ssize_t>(n, 4096)));
      } else {
        scanner.feed(buffer, static_cast<size_t>(n));
      }
    }
  }
  scanner.finish();
  int status = 0;
  // The pipes close when the child exits; wait for it within what is left of the timeout.
  while (!hung) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) break;
    if (left() <= 0) hung = true;
    else usleep(2000);
  }
  for (auto& f : fds)
    if (f.fd >= 0) close(f.fd);
  if (hung) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return {"hang", "no verdict after " + std::to_string(o.timeoutMs) + " ms; killed"};
  }
  const std::string stderrLine = scanner.first.empty() ? "" : "; stderr: " + scanner.first;
  if (WIFSIGNALED(status)) return {"crash", signalName(WTERMSIG(status)) + stderrLine};
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == kAsanExit || code == kUbsanExit) return {"sanitizer", scanner.report.empty() ? "exit status " + std::to_string(code) + stderrLine : scanner.report};
  const auto tab = verdictLine.find('\t');
  const auto end = verdictLine.find('\n');
  if (code != 0 || tab == std::string::npos || end == std::string::npos || tab > end) {
    return {"crash", "exited with status " + std::to_string(code) + " without a verdict" + stderrLine};
  }
  return {verdictLine.substr(0, tab), verdictLine.substr(tab + 1, end - tab - 1)};
}

bool parseLong(const std::string& s, long& out) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end || errno || v <= 0) return false;
  out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--target" && hasValue) o.target = argv[++i];
    else if (a == "--timeout-ms" && hasValue && parseLong(argv[i + 1], o.timeoutMs)) ++i;
    else if (a == "--memory-mb" && hasValue && parseLong(argv[i + 1], o.memoryMb)) ++i;
    else {
      std::cerr << "valo-fuzz-target: bad argument " << a << "\n" << kUsage;
      return 2;
    }
  }
#ifdef VALO_FUZZ_SELF_TEST
  const bool known = o.target.rfind("self-", 0) == 0;
#else
  const bool known = o.target == "valo" || o.target == "fbx" || o.target == "image";
#endif
  if (!known) {
    std::cerr << "valo-fuzz-target: --target is valo, fbx or image\n" << kUsage;
    return 2;
  }
  signal(SIGPIPE, SIG_IGN);
  std::string path;
  while (std::getline(std::cin, path)) {
    const auto [verdict, detail] = runOne(o, path);
    std::string shown = path;  // the path as given, but for what would break the line's columns
    for (auto& c : shown)
      if (c == '\t' || c == '\n' || c == '\r') c = ' ';
    const std::string line = shown + "\t" + verdict + "\t" + oneLine(detail) + "\n";
    if (std::fwrite(line.data(), 1, line.size(), stdout) != line.size() || std::fflush(stdout) != 0) return 1;  // stdout closed
  }
  return 0;
}
