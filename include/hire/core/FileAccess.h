#ifndef HIRE_CORE_FILE_ACCESS_H
#define HIRE_CORE_FILE_ACCESS_H

#include <functional>
#include <iosfwd>
#include <string>

namespace hire
{
    /// Throws InvalidInput naming what and path unless path is a regular file this process can
    /// open for reading: a missing file, a folder or a device is refused before any work.
    void requireReadableFile(const std::string &path, const std::string &what);

    /// The content of a file that passes requireReadableFile; a read that fails half way throws
    /// InvalidInput naming what and path.
    std::string readFileText(const std::string &path, const std::string &what);

    /**
     * Throws InvalidInput naming what and dir unless this process can create files in dir: dir
     * must not be empty and, if it exists, be a folder; if it does not exist yet, its nearest
     * existing ancestor must be a folder. The check creates (and removes) one probe file in that
     * folder, because permissions alone do not tell (root, read-only mounts, /proc, /sys); it
     * creates no folder, so a refused run leaves nothing behind.
     */
    void requireWritableFolder(const std::string &dir, const std::string &what);

    /// Throws InvalidInput naming path when no regular file could be written there: a folder, a
    /// device or pipe of that name (a link to /dev/full), or a file this process may not write.
    /// A path that does not exist passes (requireWritableFolder checks its folder). Run before
    /// the work whose result goes there, so that it is not lost at the end.
    void requireWritableFile(const std::string &path);

    /// Writes path through write(stream) and verifies the result: a file that cannot be opened
    /// (a folder of that name), a full device or any failed write, found at flush or close,
    /// throws InvalidInput naming path. Without the check such a file is silently missing.
    void writeFileChecked(const std::string &path,
                          const std::function<void(std::ostream &)> &write);
}  // namespace hire

#endif
