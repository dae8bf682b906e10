// Messages are one line of bounded length (README, "Exit status"), whatever
// a file or a library puts into them: a 1 MB data URI quoted by tinygltf, a
// material name holding a newline.
#pragma once

#include <string>

namespace ps {

// The longest problem text a message carries, the file's path aside.
constexpr size_t kMaxMessageChars = 200;

// `text` with every control character (newline, tab, ...) turned into a
// space and, when longer than max_chars, cut there (not inside a UTF-8
// character) and ended with "...".
inline std::string one_line(const std::string& text, size_t max_chars = kMaxMessageChars) {
  std::string line = text;
  for (char& ch : line)
    if ((unsigned char)ch < 0x20 || ch == 0x7f) ch = ' ';
  while (!line.empty() && line.back() == ' ') line.pop_back();
  if (line.size() <= max_chars) return line;
  size_t cut = max_chars;
  while (cut > 0 && ((unsigned char)line[cut] & 0xc0) == 0x80) --cut;  // a continuation byte
  return line.substr(0, cut) + "...";
}

}  // namespace ps
