// Checked reading and writing of the files a run reads and writes (issue 33: no silent output).
#include "hire/core/FileAccess.h"

#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "hire/core/Types.h"

namespace fs = std::filesystem;

namespace hire
{
    namespace
    {
        std::string quoted(const std::string &what, const std::string &path)
        {
            return what + " '" + path + "'";
        }

        /// The folder the first file under dir will be created in: dir itself, or, when it does
        /// not exist yet, its nearest existing ancestor (create_directories starts there).
        fs::path nearestExisting(const fs::path &dir, const std::string &what)
        {
            fs::path p = fs::absolute(dir);
            std::error_code ec;
            while (!fs::exists(p, ec))
            {
                if (ec || !p.has_relative_path())
                    throw InvalidInput(quoted(what, dir.string()) + ": cannot be inspected (" +
                                       ec.message() + ")");
                p = p.parent_path();
            }
            if (!fs::is_directory(p, ec))
                throw InvalidInput(quoted(what, dir.string()) + ": " + p.string() +
                                   " is not a folder");
            return p;
        }
    }  // namespace

    void requireReadableFile(const std::string &path, const std::string &what)
    {
        std::error_code ec;
        const fs::file_status st = fs::status(path, ec);
        if (path.empty() || !fs::exists(st))
            throw InvalidInput(quoted(what, path) + ": file not found");
        if (fs::is_directory(st))
            throw InvalidInput(quoted(what, path) + ": is a folder, not a file");
        if (!fs::is_regular_file(st))
            throw InvalidInput(quoted(what, path) + ": is not a regular file");
        if (!std::ifstream(path).is_open())
            throw InvalidInput(quoted(what, path) + ": cannot be read (" + std::strerror(errno) +
                               ")");
    }

    std::string readFileText(const std::string &path, const std::string &what)
    {
        requireReadableFile(path, what);
        std::ifstream in(path, std::ios_base::binary);
        try
        {
            // libstdc++'s filebuf throws on a failed read(2) instead of setting badbit.
            std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
            if (!in.bad())
                return text;
        }
        catch (const std::ios_base::failure &)
        {
        }
        throw InvalidInput(quoted(what, path) + ": read error");
    }

    void requireWritableFolder(const std::string &dir, const std::string &what)
    {
        if (dir.empty())
            throw InvalidInput(what + " is empty (name a folder; '.' is the current one)");
        const fs::path folder = nearestExisting(dir, what);
        std::string probe = (folder / ".hire-write-probe-XXXXXX").string();
        const int fd = mkstemp(probe.data());
        if (fd < 0)
            throw InvalidInput(quoted(what, dir) + ": cannot create files in " + folder.string() +
                               " (" + std::strerror(errno) + ")");
        close(fd);
        unlink(probe.c_str());
    }

    void requireWritableFile(const std::string &path)
    {
        std::error_code ec;
        const fs::file_status st = fs::status(path, ec);
        if (!fs::exists(st))
            return;
        if (fs::is_directory(st))
            throw InvalidInput("cannot write '" + path + "': a folder of that name is in the way");
        if (!fs::is_regular_file(st))
            throw InvalidInput("cannot write '" + path +
                               "': it is not a regular file (a device, pipe or socket)");
        if (access(path.c_str(), W_OK) != 0)
            throw InvalidInput("cannot write '" + path + "': " + std::strerror(errno));
    }

    void writeFileChecked(const std::string &path, const std::function<void(std::ostream &)> &write)
    {
        std::ofstream out(path, std::ios_base::binary | std::ios_base::trunc);
        if (!out.is_open())
            throw InvalidInput("cannot write '" + path + "': " + std::strerror(errno));
        write(out);
        out.flush();
        out.close();
        if (!out)
            throw InvalidInput("writing '" + path + "' failed (disk full or write error)");
    }
}  // namespace hire
