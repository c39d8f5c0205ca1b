// The edge every command-line tool shares: parse, run, and turn every failure into exit code 2.
#ifndef HIRE_DEMOS_TOOL_MAIN_H
#define HIRE_DEMOS_TOOL_MAIN_H

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>
#include <string>

namespace hire::tools
{
    /// Exit code of every refused input and every failure the tools report (README "Bad input").
    inline constexpr int kBadInput = 2;

    /**
     * Parses argv into app, then returns body(). A command-line error prints CLI11's message
     * and returns kBadInput (CLI11's own codes, 104 for a bad number, are not the documented
     * ones); --help still returns 0. Any exception body throws is reported on stderr as
     * "<tool>: <what>" and returns kBadInput, so that no input ends in an abort (exit 134).
     */
    template <typename Body>
    int runTool(const char *tool, CLI::App &app, int argc, char **argv, Body &&body)
    {
        try
        {
            app.parse(argc, argv);
        }
        catch (const CLI::ParseError &e)
        {
            return app.exit(e) == 0 ? 0 : kBadInput;
        }
        try
        {
            return body();
        }
        catch (const std::bad_alloc &)
        {
            std::cerr << tool << ": out of memory" << std::endl;
        }
        catch (const std::exception &e)
        {
            std::cerr << tool << ": " << e.what() << std::endl;
        }
        catch (...)
        {
            std::cerr << tool << ": unknown error" << std::endl;
        }
        return kBadInput;
    }
}  // namespace hire::tools

#endif
