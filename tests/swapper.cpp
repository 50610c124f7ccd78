// An attacker who can write to a build folder while geodome runs (issue 21, findings 4 and 5):
// it watches the folder with inotify and, each time a name starting with PREFIX appears,
// swaps it for a symbolic link to TARGET, outside the folder:
//   swapper DIR PREFIX TARGET SECONDS
// A file (geodome's .NAME.tmp-* temporaries) is unlinked and the link put in its place; a
// folder (.geodome-render-*) is renamed to NAME-moved and the link put in its place. It
// prints "ready" once it watches, and on exit the number of swaps it made. Plain C calls,
// so that it races as fast as the kernel lets it.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <string>
#include <sys/inotify.h>
#include <unistd.h>

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: swapper DIR PREFIX TARGET SECONDS\n");
        return 2;
    }
    const std::string dir = argv[1], prefix = argv[2], target = argv[3];
    const double seconds = std::atof(argv[4]);
    const int in = inotify_init1(IN_CLOEXEC);
    const int dirFd = open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (in < 0 || dirFd < 0 || inotify_add_watch(in, dir.c_str(), IN_CREATE | IN_MOVED_TO) < 0) {
        std::fprintf(stderr, "swapper: cannot watch %s: %s\n", dir.c_str(), std::strerror(errno));
        return 1;
    }
    std::printf("ready\n");
    std::fflush(stdout);
    long swaps = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    alignas(inotify_event) char buf[1 << 16];
    while (std::chrono::steady_clock::now() < end) {
        pollfd p{in, POLLIN, 0};
        if (poll(&p, 1, 50) <= 0) {
            continue;
        }
        const ssize_t got = read(in, buf, sizeof buf);
        for (ssize_t at = 0; at < got;) {
            const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
            at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
            if (e->len == 0) {
                continue;
            }
            const std::string name = e->name;
            if (name.compare(0, prefix.size(), prefix) != 0 || name.find("-moved") != name.npos) {
                continue;
            }
            if (e->mask & IN_ISDIR) {
                const std::string moved = name + "-moved";
                if (renameat(dirFd, name.c_str(), dirFd, moved.c_str()) != 0) {
                    continue;
                }
            } else if (unlinkat(dirFd, name.c_str(), 0) != 0) {
                continue;
            }
            if (symlinkat(target.c_str(), dirFd, name.c_str()) == 0) {
                ++swaps;
            }
        }
    }
    std::printf("%ld\n", swaps);
    return 0;
}
