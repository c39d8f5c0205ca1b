#ifndef HIRE_TESTS_SIM_SIM_TEST_UTIL_H
#define HIRE_TESTS_SIM_SIM_TEST_UTIL_H

#include <sys/wait.h>
#include <cstdio>
#include <string>

#include "hire/core/Types.h"

namespace hire::test
{
    /// Message of the InvalidInput thrown by f ("" if none).
    template <typename F>
    std::string errorOf(F f)
    {
        try
        {
            f();
        }
        catch (const hire::InvalidInput &e)
        {
            return e.what();
        }
        return "";
    }

    /// Runs a shell command; returns its exit code (-1 when it did not exit) and its standard
    /// output in out.
    inline int runCommand(const std::string &command, std::string &out)
    {
        out.clear();
        FILE *pipe = popen(command.c_str(), "r");
        if (!pipe)
            return -1;
        char buf[4096];
        while (std::size_t n = fread(buf, 1, sizeof buf, pipe))
            out.append(buf, n);
        const int status = pclose(pipe);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
}  // namespace hire::test

#endif
