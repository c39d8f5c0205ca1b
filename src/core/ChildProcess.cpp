// Work in a forked child process, its answer through a pipe (ChildProcess.h).

#include "hire/core/ChildProcess.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace hire
{
    namespace
    {
        bool writeAll(int fd, const char *data, std::size_t size)
        {
            while (size > 0)
            {
                const ssize_t n = ::write(fd, data, size);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                    return false;
                data += n;
                size -= static_cast<std::size_t>(n);
            }
            return true;
        }

        std::string readAll(int fd)
        {
            std::string out;
            char buffer[65536];
            for (;;)
            {
                const ssize_t n = ::read(fd, buffer, sizeof buffer);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                    return out;
                out.append(buffer, static_cast<std::size_t>(n));
            }
        }

        /// The child's side: one tag byte ('R' returned, 'T' threw), then the bytes.
        [[noreturn]] void childMain(int fd, const std::function<std::string()> &work)
        {
            // The caller's handlers (a test framework's, a sanitizer's) would catch a crash and
            // carry on in the child's copy of the caller: a crash ends the child instead.
            for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
                std::signal(sig, SIG_DFL);
            char tag = 'R';
            std::string bytes;
            try
            {
                bytes = work();
            }
            catch (const std::exception &e)
            {
                tag = 'T';
                bytes = e.what();
            }
            catch (...)
            {
                tag = 'T';
                bytes = "an exception that is not a std::exception";
            }
            const bool ok = writeAll(fd, &tag, 1) && writeAll(fd, bytes.data(), bytes.size());
            ::close(fd);
            ::_exit(ok ? 0 : 1);
        }
    }  // namespace

    ChildResult runInChildProcess(const std::function<std::string()> &work)
    {
        int fds[2];
        if (::pipe(fds) != 0)
            throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
        const pid_t pid = ::fork();
        if (pid < 0)
        {
            const int err = errno;
            ::close(fds[0]);
            ::close(fds[1]);
            throw std::runtime_error(std::string("fork: ") + std::strerror(err));
        }
        if (pid == 0)
        {
            ::close(fds[0]);
            childMain(fds[1], work);
        }
        ::close(fds[1]);
        // Read before waiting: a result larger than the pipe's buffer would block the child.
        std::string answer = readAll(fds[0]);
        ::close(fds[0]);
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
        {
        }
        ChildResult result;
        const bool exitedClean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (WIFSIGNALED(status))
            result.signal = WTERMSIG(status);
        if (!exitedClean || answer.empty() || (answer[0] != 'R' && answer[0] != 'T'))
            return result;  // Crashed
        result.outcome = answer[0] == 'R' ? ChildOutcome::Returned : ChildOutcome::Threw;
        result.bytes = answer.substr(1);
        return result;
    }
}  // namespace hire
