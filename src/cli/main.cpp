// photonshoot: the command line. Dispatches to a command; turns errors into
// one line on stderr and the exit status (0 ok, 1 failed run, 2 bad input).
#include <fcntl.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "util/error.h"
#include "util/fatal_signals.h"
#include "util/memory.h"
#include "util/one_line.h"

namespace {

struct Command {
  const char* name;
  size_t positional;
  int (*run)(const ps::Args&);
};

const Command kCommands[] = {
    {"render", 1, ps::run_render},
    {"trace-rays", 3, ps::run_trace_rays},
    {"trace-photons", 3, ps::run_trace_photons},
    {"compare", 2, ps::run_compare},
    {"info", 1, ps::run_info},
};

// One line on stderr, however long or many-lined the message, bounded to
// twice kMaxMessageChars: room for the path it starts with and the problem.
int report(const char* command, const std::string& message, int status) {
  std::fprintf(stderr, "photonshoot %s: %s\n", command, ps::one_line(message, 2 * ps::kMaxMessageChars).c_str());
  return status;
}

// Descriptors 0, 1 and 2 that the caller closed (`2>&-`) are opened on
// /dev/null (the lowest free descriptor is the one closed): else the first
// file the program opens would get one of them, and its messages (the
// progress line on stderr) would go into that file.
void open_standard_descriptors() {
  for (int fd = 0; fd <= 2; ++fd)
    if (fcntl(fd, F_GETFD) == -1 && errno == EBADF) open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
}

}  // namespace

int main(int argc, char** argv) {
  open_standard_descriptors();
  // A file-size limit then fails the write (EFBIG), which names the file
  // and exits 1, instead of killing the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  // A closed pipe on stdout or stderr then fails the write (EPIPE): the
  // messages are lost, never the render or its files.
  std::signal(SIGPIPE, SIG_IGN);
  ps::remove_temporaries_on_fatal_signals();
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    std::fputs(ps::help_text("").c_str(), words.empty() ? stderr : stdout);
    return words.empty() ? 2 : 0;
  }
  if (words[0] == "--version") {
    std::printf("photonshoot %s\n", PHOTONSHOOT_VERSION);
    return 0;
  }
  for (const Command& c : kCommands) {
    if (words[0] != c.name) continue;
    std::vector<std::string> rest(words.begin() + 1, words.end());
    for (const std::string& w : rest) {
      if (w == "--help" || w == "-h") {
        std::fputs(ps::help_text(c.name).c_str(), stdout);
        return 0;
      }
    }
    try {
      const ps::Args args = ps::parse_args(c.name, rest, c.positional);
      const int status = c.run(args);
      // An option the table says the command reads but it did not: the
      // table and the code disagree, and the option was silently ignored.
      const std::vector<std::string> unread = args.unread();
      if (!unread.empty()) throw std::logic_error(std::string(c.name) + " did not read " + unread.front());
      return status;
    } catch (const ps::InputError& e) {
      return report(c.name, e.what(), 2);
    } catch (const ps::RunError& e) {
      return report(c.name, e.what(), 1);
    } catch (const std::bad_alloc&) {
      // The readers name the file and size they ran out on; this is the
      // rest (the render's own memory).
      return report(c.name, "out of memory (peak resident memory " + std::to_string(long(ps::peak_memory_mib())) +
                                " MiB)", 1);
    } catch (const std::exception& e) {
      return report(c.name, std::string("internal error: ") + e.what(), 1);
    }
  }
  std::fprintf(stderr, "photonshoot: unknown command '%s' (see photonshoot --help)\n", words[0].c_str());
  return 2;
}
