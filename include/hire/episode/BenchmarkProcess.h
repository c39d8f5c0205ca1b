#ifndef HIRE_EPISODE_BENCHMARK_PROCESS_H
#define HIRE_EPISODE_BENCHMARK_PROCESS_H

#include <sys/types.h>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hire::episode
{
    /// How a child process ended, as the benchmark log records it (an episode that
    /// crashes is a run with status "Crash", not a missing run).
    struct ProcessResult
    {
        int exitCode{-1};     ///< exit status; -1 when killed by a signal or never started
        int signal{0};        ///< terminating signal, 0 if none
        double wallTimeS{0};  ///< wall-clock seconds from start to exit
        double maxRssMb{0};   ///< peak resident set size of the child (MiB, from wait4 rusage)
        bool ok() const { return signal == 0 && exitCode == 0; }
        /// "exit 0", "exit 3" or "signal 11 (Segmentation fault)".
        std::string describe() const;
    };

    /// Limits applied to a child between fork and exec.
    struct ProcessLimits
    {
        double memoryMb{0};  ///< address-space limit (MiB, RLIMIT_AS); 0 = none, [0, 1e7]
        void validate() const;
    };

    /// Thrown by ProcessPool::waitAny() of a pool that forwards signals once SIGINT or SIGTERM
    /// has arrived: the children got the signal too and have all been reaped.
    class Interrupted : public std::runtime_error
    {
    public:
        explicit Interrupted(int signal);
        int signal() const { return signal_; }
        /// The exit code a process stopped by the signal reports by convention: 128 + signal.
        int exitCode() const { return 128 + signal_; }

    private:
        int signal_;
    };

    /**
     * A pool of child processes (fork + exec, as `--jobs N` of hire_benchmark needs): start()
     * launches a program with its standard output and error redirected to files, waitAny() reaps
     * the next one of *this pool's* children that ends and reports its exit status, wall time and
     * peak memory. Not thread-safe; one pool per process is intended.
     */
    class ProcessPool
    {
    public:
        /**
         * With forwardSignals, SIGINT and SIGTERM sent to this process while the pool lives are
         * sent on to its running children, and waitAny() then reaps them all and throws
         * Interrupted: a benchmark stopped through its own PID (kill, a job scheduler) leaves
         * no episode running. Without it the children would outlive the parent, which the
         * signal ends before any destructor runs. The previous handlers are restored with the
         * pool; at most one pool forwards at a time (InvalidInput otherwise).
         */
        explicit ProcessPool(bool forwardSignals = false);
        ProcessPool(const ProcessPool &) = delete;
        ProcessPool &operator=(const ProcessPool &) = delete;
        /// Kills (SIGTERM) and reaps the children still running; restores the signal handlers.
        ~ProcessPool();

        /// Starts argv[0] (a path; no PATH search) with arguments argv; stdoutPath / stderrPath
        /// receive its output ("" = inherit ours). Returns the child's pid. Throws InvalidInput
        /// when argv is empty, the program is not executable or an output file cannot be opened.
        pid_t start(const std::vector<std::string> &argv, const std::string &stdoutPath,
                    const std::string &stderrPath, const ProcessLimits &limits = ProcessLimits());

        /// Blocks until one of this pool's children ends; returns its pid and result. Throws
        /// InvalidInput when the pool has no running child, Interrupted when it forwards signals
        /// and one arrived.
        std::pair<pid_t, ProcessResult> waitAny();

        std::size_t running() const { return started_.size(); }

        /// When the pool forwards signals and one has arrived: stops and reaps every child and
        /// throws Interrupted. waitAny() calls it; call it after the last waitAny() too, for a
        /// signal that came when no child was left.
        void throwIfInterrupted();

    private:
        /// Signals every running child with signo and reaps them all.
        void stopAll(int signo);

        std::map<pid_t, double> started_;  ///< pid -> start time (steady clock seconds)
        bool forwardSignals_;
    };

    /// Runs argv to completion (ProcessPool with one child) and returns how it ended.
    ProcessResult runProcess(const std::vector<std::string> &argv,
                             const std::string &stdoutPath = "",
                             const std::string &stderrPath = "");

    /// Absolute path of the running executable (/proc/self/exe).
    std::string currentExecutable();

    /// True when path names a regular file we may execute.
    bool isExecutable(const std::string &path);

    /// This machine's host name ("UNKNOWN" if it has none).
    std::string hostName();

    /// "<CPU model name> (<n> logical cores)" from /proc/cpuinfo, "unknown CPU" without it.
    std::string cpuDescription();
}  // namespace hire::episode

#endif
