#include "pdf_page_group.hpp"

#include <cstddef>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

namespace rotviz::render {
namespace {

// A reader of PDF's object syntax (ISO 32000-1, 7.2–7.3) over the bytes of one file: enough to
// walk a dictionary's entries and to step over any value, never past the end.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}

  struct Entry {
    std::size_t keyAt = 0;  // where the key's '/' is
    std::string_view key;   // without the '/'
    std::size_t valueAt = 0;
    std::size_t valueEnd = 0;
  };

  [[nodiscard]] static bool isSpace(char c) {
    return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\0';
  }
  [[nodiscard]] static bool isDelimiter(char c) {
    return c == '(' || c == ')' || c == '<' || c == '>' || c == '[' || c == ']' || c == '{' ||
           c == '}' || c == '/' || c == '%';
  }

  // Past white space and comments.
  [[nodiscard]] std::size_t skip(std::size_t at) const {
    while (at < bytes_.size()) {
      if (isSpace(bytes_[at])) {
        ++at;
      } else if (bytes_[at] == '%') {
        while (at < bytes_.size() && bytes_[at] != '\n' && bytes_[at] != '\r') {
          ++at;
        }
      } else {
        break;
      }
    }
    return at;
  }

  // A run of regular characters (a number or a keyword) at `at`.
  [[nodiscard]] std::string_view word(std::size_t at) const {
    std::size_t end = at;
    while (end < bytes_.size() && !isSpace(bytes_[end]) && !isDelimiter(bytes_[end])) {
      ++end;
    }
    return bytes_.substr(at, end - at);
  }

  [[nodiscard]] static bool isInteger(std::string_view w) {
    if (w.empty()) {
      return false;
    }
    for (const char c : w) {
      if (c < '0' || c > '9') {
        return false;
      }
    }
    return true;
  }

  // The end of the value at `at` (white space skipped before it), or nothing where it is not
  // one. An indirect reference (`8 0 R`) is one value.
  [[nodiscard]] std::optional<std::size_t> value(std::size_t at, int depth = 0) const {
    if (depth > kMaxDepth || at >= bytes_.size()) {
      return std::nullopt;
    }
    const char c = bytes_[at];
    if (c == '<' && at + 1 < bytes_.size() && bytes_[at + 1] == '<') {
      std::vector<Entry> ignored;
      return dictionary(at, ignored, depth + 1);
    }
    if (c == '<') {  // a hex string
      const std::size_t end = bytes_.find('>', at);
      return end == std::string_view::npos ? std::nullopt : std::optional(end + 1);
    }
    if (c == '(') {  // a literal string: balanced parentheses, backslash escapes
      int open = 0;
      for (std::size_t i = at; i < bytes_.size(); ++i) {
        if (bytes_[i] == '\\') {
          ++i;
        } else if (bytes_[i] == '(') {
          ++open;
        } else if (bytes_[i] == ')' && --open == 0) {
          return i + 1;
        }
      }
      return std::nullopt;
    }
    if (c == '[') {
      std::size_t i = skip(at + 1);
      while (i < bytes_.size() && bytes_[i] != ']') {
        const std::optional<std::size_t> end = value(i, depth + 1);
        if (!end) {
          return std::nullopt;
        }
        i = skip(*end);
      }
      return i < bytes_.size() ? std::optional(i + 1) : std::nullopt;
    }
    if (c == '/') {
      return at + 1 + word(at + 1).size();
    }
    const std::string_view first = word(at);
    if (first.empty()) {
      return std::nullopt;
    }
    std::size_t end = at + first.size();
    if (isInteger(first)) {  // perhaps `N G R`
      const std::size_t g = skip(end);
      const std::string_view generation = word(g);
      if (isInteger(generation)) {
        const std::size_t r = skip(g + generation.size());
        if (word(r) == "R") {
          end = r + 1;
        }
      }
    }
    return end;
  }

  // The entries of the dictionary at `at` ("<<"), and its end.
  [[nodiscard]] std::optional<std::size_t> dictionary(std::size_t at, std::vector<Entry>& entries,
                                                      int depth = 0) const {
    if (depth > kMaxDepth || bytes_.substr(at, 2) != "<<") {
      return std::nullopt;
    }
    std::size_t i = skip(at + 2);
    while (i < bytes_.size()) {
      if (bytes_.substr(i, 2) == ">>") {
        return i + 2;
      }
      if (bytes_[i] != '/') {
        return std::nullopt;
      }
      Entry entry;
      entry.keyAt = i;
      entry.key = word(i + 1);
      entry.valueAt = skip(i + 1 + entry.key.size());
      const std::optional<std::size_t> end = value(entry.valueAt, depth + 1);
      if (!end) {
        return std::nullopt;
      }
      entry.valueEnd = *end;
      entries.push_back(entry);
      i = skip(*end);
    }
    return std::nullopt;
  }

  // The offsets of the objects in use that the last cross-reference table lists.
  [[nodiscard]] std::vector<std::size_t> objectOffsets() const {
    std::vector<std::size_t> out;
    const std::size_t start = bytes_.rfind("startxref");
    if (start == std::string_view::npos) {
      return out;
    }
    const std::size_t number = skip(start + 9);
    const std::string_view offset = word(number);
    if (!isInteger(offset) || offset.size() > 15) {
      return out;
    }
    std::size_t i = std::strtoull(std::string(offset).c_str(), nullptr, 10);
    if (i >= bytes_.size() || word(i) != "xref") {
      return out;  // a cross-reference stream, or not a PDF of this kind
    }
    i = skip(i + 4);
    // Subsections: `first count`, then `count` entries of `offset generation n|f`.
    while (i < bytes_.size() && isInteger(word(i))) {
      const std::string_view first = word(i);
      i = skip(i + first.size());
      const std::string_view count = word(i);
      if (!isInteger(count) || count.size() > 9) {
        return {};
      }
      i = skip(i + count.size());
      const std::size_t entries = std::strtoull(std::string(count).c_str(), nullptr, 10);
      for (std::size_t k = 0; k < entries; ++k) {
        const std::string_view at = word(i);
        i = skip(i + at.size());
        const std::string_view generation = word(i);
        i = skip(i + generation.size());
        const std::string_view kind = word(i);
        i = skip(i + kind.size());
        if (!isInteger(at) || at.size() > 15 || !isInteger(generation) ||
            (kind != "n" && kind != "f")) {
          return {};
        }
        if (kind == "n") {
          out.push_back(std::strtoull(std::string(at).c_str(), nullptr, 10));
        }
      }
    }
    return out;
  }

  // The dictionary that the object at `offset` (`N G obj <<`) starts with, if it does.
  [[nodiscard]] std::optional<std::size_t> objectDictionary(std::size_t offset) const {
    std::size_t i = skip(offset);
    for (int k = 0; k < 2; ++k) {  // the object and generation numbers
      const std::string_view w = word(i);
      if (!isInteger(w)) {
        return std::nullopt;
      }
      i = skip(i + w.size());
    }
    if (word(i) != "obj") {
      return std::nullopt;
    }
    i = skip(i + 3);
    return bytes_.substr(i, 2) == "<<" ? std::optional(i) : std::nullopt;
  }

  [[nodiscard]] std::string_view text(std::size_t from, std::size_t to) const {
    return bytes_.substr(from, to - from);
  }

 private:
  static constexpr int kMaxDepth = 64;
  std::string_view bytes_;
};

}  // namespace

int dropPageGroups(std::string& pdf) {
  const Reader reader(pdf);
  int dropped = 0;
  for (const std::size_t offset : reader.objectOffsets()) {
    if (offset >= pdf.size()) {
      continue;
    }
    const std::optional<std::size_t> at = reader.objectDictionary(offset);
    std::vector<Reader::Entry> entries;
    if (!at || !reader.dictionary(*at, entries)) {
      continue;
    }
    bool page = false;
    const Reader::Entry* group = nullptr;
    for (const Reader::Entry& e : entries) {
      page = page || (e.key == "Type" && reader.text(e.valueAt, e.valueEnd) == "/Page");
      if (e.key == "Group") {
        group = &e;
      }
    }
    if (page && group != nullptr) {
      for (std::size_t i = group->keyAt; i < group->valueEnd; ++i) {
        if (pdf[i] != '\n' && pdf[i] != '\r') {
          pdf[i] = ' ';
        }
      }
      ++dropped;
    }
  }
  return dropped;
}

}  // namespace rotviz::render
