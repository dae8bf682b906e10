// Every input file (scene and the buffers it names, rays, EXR images) is
// read only when it is a regular file. A directory opens like a file but
// reports a size of 2^63 - 1 bytes, and a FIFO blocks the first read until
// someone writes to it: both are refused, naming the file, before any
// byte is read.
#pragma once

#include <string>
#include <vector>

namespace ps {

// What is wrong with reading `path` as an input: "" when it is a regular
// file that exists, else the problem, e.g. "is a directory, not a regular
// file" or "cannot open file: No such file or directory".
std::string input_file_problem(const std::string& path);

// Throws InputError("<path>: <problem>") for what input_file_problem names.
void require_regular_file(const std::string& path);

// The whole file. Throws InputError("<path>: <problem>") as above or when a
// read fails, RunError("<path>: out of memory ...") naming the size when
// its bytes do not fit in memory.
std::vector<unsigned char> read_input_file(const std::string& path);

}  // namespace ps
