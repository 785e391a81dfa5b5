// Reading an input file whole, with a size limit and without blocking on what is not a file.
//
// A problem file or a solution.json is read into memory before it is parsed. Without a limit,
// --problem=/dev/zero grows memory without end, and a FIFO blocks the open forever. So:
//
//   1. open(2) with O_NONBLOCK (a FIFO with no writer does not block the open), fstat(2) it;
//   2. only a regular file is read: a directory, FIFO, device or socket is an InputError;
//   3. a file larger than `max_bytes` is an InputError before any of it is read; the read
//      itself stops at max_bytes + 1, so a file that grows meanwhile is caught too.
//
// Example:
//   const std::string text = ReadBoundedFile(path, kMaxProblemFileBytes, "problem file");
#ifndef DIRTREL_SOLVER_IO_BOUNDED_FILE_H_
#define DIRTREL_SOLVER_IO_BOUNDED_FILE_H_

#include <cstdint>
#include <string>

namespace dirtrel {

// The contents of the regular file `path`, at most `max_bytes` long. `what` names the kind of
// file in messages ("problem file", "solution file").
// @throws InputError naming `path`, e.g. "x.yaml: is a directory, not a problem file; give a
//         file", "/dev/zero: is a character device, not a problem file; give a regular file",
//         "big.yaml: is 52428800 bytes, larger than the 1048576 bytes a problem file may have
//         (docs/problem_files.md, "Input limits"); ...", or the operating system's reason
//         (strerror).
std::string ReadBoundedFile(const std::string& path, std::uintmax_t max_bytes,
                            const std::string& what);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_BOUNDED_FILE_H_
