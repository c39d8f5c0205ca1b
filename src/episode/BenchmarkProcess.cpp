#include "hire/episode/BenchmarkProcess.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "hire/core/Types.h"

namespace hire::episode
{
    namespace
    {
        double nowSeconds()
        {
            return std::chrono::duration<double>(
                       std::chrono::steady_clock::now().time_since_epoch())
                .count();
        }

        /// The signals a forwarding pool passes on to its children.
        constexpr int kForwarded[] = {SIGINT, SIGTERM};
        /// The children of the forwarding pool, for the handler (0: a free slot); lock-free
        /// atomics are async-signal-safe. As many as SweepParams::jobs allows.
        std::atomic<pid_t> gForwardTo[1024];
        volatile std::sig_atomic_t gReceived = 0;
        std::atomic<bool> gForwarding{false};
        struct sigaction gPrevious[std::size(kForwarded)];

        extern "C" void forwardSignal(int signo)
        {
            gReceived = signo;
            for (const auto &slot : gForwardTo)
                if (const pid_t pid = slot.load(); pid > 0)
                    kill(pid, signo);
        }

        void registerChild(pid_t pid)
        {
            for (auto &slot : gForwardTo)
            {
                pid_t expected = 0;
                if (slot.compare_exchange_strong(expected, pid))
                    return;
            }
            kill(pid, SIGTERM);  // cannot happen with at most 1024 jobs; never leave one unseen
            throw InvalidInput("too many child processes to forward signals to");
        }

        void unregisterChild(pid_t pid)
        {
            for (auto &slot : gForwardTo)
            {
                pid_t expected = pid;
                if (slot.compare_exchange_strong(expected, 0))
                    return;
            }
        }

        /// SIGINT and SIGTERM held back for a scope: one that arrives between fork() and the
        /// child's registration is delivered after it, when the handler knows the child.
        class HeldSignals
        {
        public:
            HeldSignals()
            {
                sigset_t set;
                sigemptyset(&set);
                for (const int s : kForwarded)
                    sigaddset(&set, s);
                pthread_sigmask(SIG_BLOCK, &set, &previous_);
            }
            ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
            HeldSignals(const HeldSignals &) = delete;
            HeldSignals &operator=(const HeldSignals &) = delete;
            const sigset_t &previous() const { return previous_; }

        private:
            sigset_t previous_;
        };

        /// Child side: sends errno to the parent through the close-on-exec pipe and exits.
        [[noreturn]] void childFail(int reportFd)
        {
            const int e = errno;
            ssize_t ignored = write(reportFd, &e, sizeof e);
            (void)ignored;
            _exit(127);
        }

        /// Child side of start(): redirect, limit, exec. Only async-signal-safe calls. The
        /// forwarding handler gives way to the one before the pool (SIG_IGN stays ignored across
        /// exec), then the signals held since before fork() are let through.
        [[noreturn]] void execChild(char *const *argv, const char *out, const char *err,
                                    rlim_t memoryBytes, int reportFd, bool forwarding,
                                    const sigset_t &mask)
        {
            auto fail = [reportFd]() { childFail(reportFd); };
            for (std::size_t i = 0; forwarding && i < std::size(kForwarded); ++i)
                sigaction(kForwarded[i], &gPrevious[i], nullptr);
            pthread_sigmask(SIG_SETMASK, &mask, nullptr);
            const int flags = O_WRONLY | O_CREAT | O_TRUNC;
            if (out != nullptr)
            {
                const int fd = open(out, flags, 0644);
                if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0)
                    fail();
                close(fd);
            }
            if (err != nullptr)
            {
                const int fd = open(err, flags, 0644);
                if (fd < 0 || dup2(fd, STDERR_FILENO) < 0)
                    fail();
                close(fd);
            }
            if (memoryBytes > 0)
            {
                const rlimit lim{memoryBytes, memoryBytes};
                if (setrlimit(RLIMIT_AS, &lim) != 0)
                    fail();
            }
            execv(argv[0], argv);
            childFail(reportFd);
        }
    }  // namespace

    std::string ProcessResult::describe() const
    {
        if (signal != 0)
            return "signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
        return "exit " + std::to_string(exitCode);
    }

    void ProcessLimits::validate() const
    {
        requireInRange(memoryMb, 0.0, 1e7, "process memory limit (MiB)");
    }

    Interrupted::Interrupted(int signal)
        : std::runtime_error(std::string("interrupted by signal ") + std::to_string(signal) + " (" +
                             strsignal(signal) + "); the running children were stopped"),
          signal_(signal)
    {
    }

    ProcessPool::ProcessPool(bool forwardSignals) : forwardSignals_(forwardSignals)
    {
        if (!forwardSignals_)
            return;
        if (gForwarding.exchange(true))
            throw InvalidInput("another ProcessPool already forwards signals");
        gReceived = 0;
        struct sigaction action
        {
        };
        action.sa_handler = forwardSignal;
        sigemptyset(&action.sa_mask);
        for (std::size_t i = 0; i < std::size(kForwarded); ++i)
            sigaction(kForwarded[i], &action, &gPrevious[i]);
    }

    ProcessPool::~ProcessPool()
    {
        stopAll(SIGTERM);
        if (!forwardSignals_)
            return;
        for (std::size_t i = 0; i < std::size(kForwarded); ++i)
            sigaction(kForwarded[i], &gPrevious[i], nullptr);
        gForwarding = false;
    }

    void ProcessPool::stopAll(int signo)
    {
        for (const auto &entry : started_)
            kill(entry.first, signo);
        for (const auto &entry : started_)
        {
            while (waitpid(entry.first, nullptr, 0) < 0 && errno == EINTR)
            {
            }
            if (forwardSignals_)
                unregisterChild(entry.first);
        }
        started_.clear();
    }

    void ProcessPool::throwIfInterrupted()
    {
        if (!forwardSignals_ || gReceived == 0)
            return;
        const int signo = gReceived;
        stopAll(signo);
        throw Interrupted(signo);
    }

    pid_t ProcessPool::start(const std::vector<std::string> &argv, const std::string &stdoutPath,
                             const std::string &stderrPath, const ProcessLimits &limits)
    {
        limits.validate();
        if (argv.empty())
            throw InvalidInput("cannot start a process without a program");
        if (!isExecutable(argv[0]))
            throw InvalidInput("program '" + argv[0] + "' is not an executable file");
        std::vector<char *> args;
        for (const std::string &a : argv)
            args.push_back(const_cast<char *>(a.c_str()));
        args.push_back(nullptr);
        const rlim_t memoryBytes = rlim_t(limits.memoryMb * 1024.0 * 1024.0);
        int report[2];
        if (pipe2(report, O_CLOEXEC) != 0)
            throw InvalidInput(std::string("pipe failed: ") + std::strerror(errno));
        const double t0 = nowSeconds();
        const HeldSignals held;
        const pid_t pid = fork();
        if (pid < 0)
        {
            close(report[0]);
            close(report[1]);
            throw InvalidInput(std::string("fork failed: ") + std::strerror(errno));
        }
        if (pid == 0)
        {
            close(report[0]);
            execChild(args.data(), stdoutPath.empty() ? nullptr : stdoutPath.c_str(),
                      stderrPath.empty() ? nullptr : stderrPath.c_str(), memoryBytes, report[1],
                      forwardSignals_, held.previous());
        }
        if (forwardSignals_)
            registerChild(pid);
        close(report[1]);
        int childErrno = 0;
        ssize_t n;
        do
            n = read(report[0], &childErrno, sizeof childErrno);
        while (n < 0 && errno == EINTR);
        close(report[0]);
        if (n == ssize_t(sizeof childErrno))
        {
            waitpid(pid, nullptr, 0);
            if (forwardSignals_)
                unregisterChild(pid);
            throw InvalidInput("cannot start '" + argv[0] + "' (output " + stdoutPath +
                               "): " + std::strerror(childErrno));
        }
        started_[pid] = t0;
        return pid;
    }

    std::pair<pid_t, ProcessResult> ProcessPool::waitAny()
    {
        if (started_.empty())
            throw InvalidInput("waitAny: no running child process");
        while (true)
        {
            // A signal that arrives after this check kills the children, so wait4 returns.
            throwIfInterrupted();
            int status = 0;
            rusage usage{};
            const pid_t pid = wait4(-1, &status, 0, &usage);
            if (pid < 0)
            {
                if (errno == EINTR)
                    continue;
                throw InvalidInput(std::string("wait4 failed: ") + std::strerror(errno));
            }
            const auto it = started_.find(pid);
            if (it == started_.end())
                continue;  // not one of ours (none is expected in the benchmark driver)
            if (forwardSignals_)
                unregisterChild(pid);
            ProcessResult r;
            r.wallTimeS = nowSeconds() - it->second;
            r.maxRssMb = double(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
            if (WIFEXITED(status))
                r.exitCode = WEXITSTATUS(status);
            else if (WIFSIGNALED(status))
                r.signal = WTERMSIG(status);
            started_.erase(it);
            throwIfInterrupted();  // the child that ended may be one the signal stopped
            return {pid, r};
        }
    }

    ProcessResult runProcess(const std::vector<std::string> &argv, const std::string &stdoutPath,
                             const std::string &stderrPath)
    {
        ProcessPool pool;
        pool.start(argv, stdoutPath, stderrPath);
        return pool.waitAny().second;
    }

    std::string currentExecutable()
    {
        std::error_code ec;
        const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
        if (ec)
            throw InvalidInput("cannot read /proc/self/exe: " + ec.message());
        return p.string();
    }

    bool isExecutable(const std::string &path)
    {
        struct stat st
        {
        };
        return !path.empty() && stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
               access(path.c_str(), X_OK) == 0;
    }

    std::string hostName()
    {
        char name[256] = {0};
        if (gethostname(name, sizeof name - 1) != 0 || name[0] == 0)
            return "UNKNOWN";
        return name;
    }

    std::string cpuDescription()
    {
        std::ifstream in("/proc/cpuinfo");
        std::string line, model;
        int cores = 0;
        while (std::getline(in, line))
        {
            const auto colon = line.find(':');
            if (colon == std::string::npos)
                continue;
            const std::string key = line.substr(0, line.find_last_not_of(" \t", colon - 1) + 1);
            if (key == "processor")
                ++cores;
            else if (key == "model name" && model.empty())
                model = line.substr(line.find_first_not_of(' ', colon + 1));
        }
        if (cores == 0)
            return "unknown CPU";
        return (model.empty() ? std::string("unknown CPU") : model) + " (" + std::to_string(cores) +
               " logical cores)";
    }
}  // namespace hire::episode
