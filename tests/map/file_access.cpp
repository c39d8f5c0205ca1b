// Checked file access (FileAccess.h) and the grid-size limit (GridSize.h): every refusal names
// the file or the parameter.
#define BOOST_TEST_MODULE file_access
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "hire/core/FileAccess.h"
#include "hire/core/GridSize.h"

using namespace hire;
namespace fs = std::filesystem;

namespace
{
    fs::path scratch(const std::string &name)
    {
        const fs::path dir = fs::path(HIRE_BINARY_DIR) / "test_output" / "file_access" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    /// The message of the InvalidInput f throws ("" when it throws none).
    template <typename F>
    std::string refusal(F &&f)
    {
        try
        {
            f();
        }
        catch (const InvalidInput &e)
        {
            return e.what();
        }
        return "";
    }

    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_write_that_fails_at_flush_is_reported)
{
    // /dev/full opens and takes the buffered text; only flush and close see ENOSPC.
    const std::string m = refusal(
        [] { writeFileChecked("/dev/full", [](std::ostream &out) { out << "summary\n"; }); });
    BOOST_TEST(has(m, "'/dev/full'"), m);
    const fs::path dir = scratch("write");
    writeFileChecked((dir / "ok.txt").string(), [](std::ostream &out) { out << "ok\n"; });
    std::ifstream in(dir / "ok.txt");
    std::string line;
    BOOST_TEST((std::getline(in, line) && line == "ok"));
    fs::create_directory(dir / "folder.csv");
    BOOST_TEST(has(refusal([&] { requireWritableFile((dir / "folder.csv").string()); }),
                   "a folder of that name"));
    BOOST_TEST(has(refusal([] { requireWritableFile("/dev/full"); }), "not a regular file"));
    BOOST_TEST(refusal([&] { requireWritableFile((dir / "new.csv").string()); }).empty());
}

BOOST_AUTO_TEST_CASE(folders_that_cannot_take_files_are_refused_and_nothing_is_created)
{
    const fs::path dir = scratch("folders");
    std::ofstream(dir / "file") << "x";
    BOOST_TEST(
        has(refusal([&] { requireWritableFolder((dir / "file" / "out").string(), "--out"); }),
            "is not a folder"));
    BOOST_TEST(has(refusal([] { requireWritableFolder("/proc/hire_out", "--out"); }), "--out"));
    BOOST_TEST(has(refusal([] { requireWritableFolder("", "--out"); }), "--out is empty"));
    BOOST_TEST(
        refusal([&] { requireWritableFolder((dir / "a" / "b").string(), "--out"); }).empty());
    BOOST_TEST(!fs::exists(dir / "a"));  // checked, not created
    BOOST_TEST(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

BOOST_AUTO_TEST_CASE(reading_refuses_folders_and_missing_files)
{
    const fs::path dir = scratch("read");
    BOOST_TEST(has(refusal([&] { readFileText(dir.string(), "configuration file"); }),
                   "is a folder, not a file"));
    BOOST_TEST(
        has(refusal([&] { readFileText((dir / "none").string(), "world"); }), "file not found"));
    std::ofstream(dir / "empty.yaml").close();
    BOOST_TEST(readFileText((dir / "empty.yaml").string(), "configuration file").empty());
}

BOOST_AUTO_TEST_CASE(grids_over_the_limit_are_refused_naming_the_limit)
{
    const Box3 km(Vec3(0, 0, 0), Vec3(1000, 1000, 2.5));
    BOOST_TEST(gridVoxelEstimate(km, 0.1) > 2.5e9);
    const std::string m =
        refusal([&] { requireGridWithin(km, 0.1, std::size_t(1) << 26, "world 'km'", "LIMIT"); });
    BOOST_TEST(has(m, "world 'km'"), m);
    BOOST_TEST(has(m, "LIMIT raises it"), m);
    BOOST_TEST(
        refusal([&] { requireGridWithin(km, 1.0, std::size_t(1) << 26, "w", "L"); }).empty());
}
