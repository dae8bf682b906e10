// Messages are one line of bounded length (README, "Exit status"), whatever
// a file or a library puts into them: a 1 MB data URI quoted by tinygltf, a
// material name holding a newline, a path of 4000 characters.
#pragma once

#include <string>

namespace ps {

// The longest problem text a message carries, the file's path aside.
constexpr size_t kMaxMessageChars = 200;

// The longest word (a run without spaces: a path, a URI) a message keeps
// whole; a longer one keeps its first kWordHeadChars and its last
// characters (a path's file name), "..." between them. So a long path
// never pushes the problem out of a message.
constexpr size_t kMaxWordChars = 160;
constexpr size_t kWordHeadChars = 40;

namespace one_line_detail {

inline bool is_continuation(char ch) { return ((unsigned char)ch & 0xc0) == 0x80; }

// `word` shortened in its middle to at most kMaxWordChars, not inside a
// UTF-8 character.
inline std::string shortened_word(const std::string& word) {
  if (word.size() <= kMaxWordChars) return word;
  size_t head = kWordHeadChars;
  while (head > 0 && is_continuation(word[head])) --head;
  size_t tail = word.size() - (kMaxWordChars - kWordHeadChars - 3);
  while (tail < word.size() && is_continuation(word[tail])) ++tail;
  return word.substr(0, head) + "..." + word.substr(tail);
}

}  // namespace one_line_detail

// `text` with every control character (newline, tab, ...) turned into a
// space, every word longer than kMaxWordChars shortened in its middle and,
// when still longer than max_chars, cut there (not inside a UTF-8
// character) and ended with "...".
inline std::string one_line(const std::string& text, size_t max_chars = kMaxMessageChars) {
  std::string spaced = text;
  for (char& ch : spaced)
    if ((unsigned char)ch < 0x20 || ch == 0x7f) ch = ' ';
  while (!spaced.empty() && spaced.back() == ' ') spaced.pop_back();
  std::string line;
  for (size_t at = 0; at < spaced.size();) {
    const size_t end = spaced[at] == ' ' ? spaced.find_first_not_of(' ', at) : spaced.find(' ', at);
    const std::string run = spaced.substr(at, end == std::string::npos ? std::string::npos : end - at);
    line += run[0] == ' ' ? run : one_line_detail::shortened_word(run);
    at += run.size();
  }
  if (line.size() <= max_chars) return line;
  size_t cut = max_chars;
  while (cut > 0 && one_line_detail::is_continuation(line[cut])) --cut;
  return line.substr(0, cut) + "...";
}

}  // namespace ps
