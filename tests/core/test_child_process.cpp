// runInChildProcess: a result, an exception and a crash of the work come back as such, and the
// caller lives on after the crash.
#define BOOST_TEST_MODULE ChildProcess
#include <boost/test/unit_test.hpp>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "hire/core/ChildProcess.h"

using hire::ChildOutcome;
using hire::runInChildProcess;

BOOST_AUTO_TEST_CASE(a_result_larger_than_the_pipe_buffer_comes_back_whole)
{
    // 1 MiB: sixteen times Linux's 64 kiB pipe buffer, so the parent must read while the child
    // writes (waiting first would deadlock).
    std::string expected(1 << 20, '\0');
    for (std::size_t i = 0; i < expected.size(); ++i)
        expected[i] = static_cast<char>(i * 7 + 3);
    const hire::ChildResult r = runInChildProcess([&] { return expected; });
    BOOST_TEST(static_cast<int>(r.outcome) == static_cast<int>(ChildOutcome::Returned));
    BOOST_TEST(r.bytes == expected);
    BOOST_TEST(runInChildProcess([] { return std::string(); }).bytes.empty());
}

BOOST_AUTO_TEST_CASE(an_exception_comes_back_as_its_text)
{
    const hire::ChildResult r =
        runInChildProcess([]() -> std::string { throw std::invalid_argument("bad file 'x'"); });
    BOOST_TEST(static_cast<int>(r.outcome) == static_cast<int>(ChildOutcome::Threw));
    BOOST_TEST(r.bytes == "bad file 'x'");
}

BOOST_AUTO_TEST_CASE(a_crash_ends_the_child_only)
{
    int changed = 0;
    const hire::ChildResult r = runInChildProcess(
        [&]() -> std::string
        {
            changed = 1;  // the child's copy: the caller's stays 0
            std::raise(SIGKILL);
            return "never";
        });
    BOOST_TEST(static_cast<int>(r.outcome) == static_cast<int>(ChildOutcome::Crashed));
    BOOST_TEST(r.signal == SIGKILL);
    BOOST_TEST(r.bytes.empty());
    BOOST_TEST(changed == 0);

    const hire::ChildResult e = runInChildProcess([]() -> std::string { std::_Exit(3); });
    BOOST_TEST(static_cast<int>(e.outcome) == static_cast<int>(ChildOutcome::Crashed));
    BOOST_TEST(e.signal == 0);
}
