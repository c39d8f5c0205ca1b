#ifndef HIRE_CORE_CHILD_PROCESS_H
#define HIRE_CORE_CHILD_PROCESS_H

#include <functional>
#include <string>

namespace hire
{
    /// How work run by runInChildProcess ended.
    enum class ChildOutcome
    {
        Returned,  ///< work returned; ChildResult::bytes is its result
        Threw,     ///< work threw a std::exception; ChildResult::bytes is its what()
        Crashed,   ///< the child died (a signal, or an exit without an answer)
    };

    struct ChildResult
    {
        ChildOutcome outcome{ChildOutcome::Crashed};
        std::string bytes;
        int signal{0};  ///< the signal that ended the child when Crashed by one, else 0
    };

    /**
     * Runs work in a forked child process and hands its result (or exception text) back through
     * a pipe. For third-party parsers that can crash on malformed files (Assimp 5.2's COLLADA
     * importer dereferences null on a `<float_array>` without `count`): a crash there ends the
     * child, not the caller, and comes back as ChildOutcome::Crashed.
     *
     * The child shares nothing with the caller afterwards: work's side effects on memory are
     * lost, only the returned bytes come back. In the child SIGSEGV, SIGBUS, SIGFPE, SIGILL and
     * SIGABRT take their default action, whatever handlers the caller installed. The child leaves
     * through _exit (no atexit handlers, no stdio flush of the caller's buffers). Call it where no
     * other thread holds a lock work needs (glibc keeps malloc usable in the child). Throws
     * std::runtime_error when the pipe or the fork cannot be made.
     */
    ChildResult runInChildProcess(const std::function<std::string()> &work);
}  // namespace hire

#endif
