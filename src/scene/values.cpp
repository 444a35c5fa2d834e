#include "rotviz/scene/values.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <system_error>

#include "rotviz/scene/options.hpp"

namespace rotviz {
namespace {

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace

Result<double> parseLength(std::string_view text, bool zero) {
  const std::string given(text);
  const Error expected{"expected a length with its unit, such as 3.3in, 8.5cm, 85mm or 240pt"};
  char* end = nullptr;
  const double number = std::strtod(given.c_str(), &end);
  if (end == given.c_str() || !std::isfinite(number)) {
    return expected;
  }
  const std::string unit(end);
  double perInch = 0.0;
  if (unit == "in") {
    perInch = 1.0;
  } else if (unit == "cm") {
    perInch = 2.54;
  } else if (unit == "mm") {
    perInch = 25.4;
  } else if (unit == "pt") {
    perInch = option::kTexPointsPerInch;
  } else if (unit == "bp") {
    perInch = 72.0;
  } else {
    return expected;
  }
  const double inches = number / perInch;
  if (!(inches > 0.0 || (zero && inches == 0.0)) || inches > option::kMaxLengthInches) {
    return Error{std::string(zero ? "expected a length of at most "
                                  : "expected a positive length of at most ") +
                 std::to_string(static_cast<int>(option::kMaxLengthInches)) + "in"};
  }
  return inches;
}

Result<double> parseLengthPoints(std::string_view text) {
  Result<double> inches = parseLength(text);
  if (!inches) {
    return inches;
  }
  if (text.size() > 2 && text.substr(text.size() - 2) == "pt") {
    return std::strtod(std::string(text.substr(0, text.size() - 2)).c_str(), nullptr);
  }
  return *inches * option::kTexPointsPerInch;
}

std::size_t characterCount(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
  }));
}

namespace {

// Walks JSON text as it is parsed (no value is built), keeping each open object's keys.
class DuplicateKeys final : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::optional<std::string> found;

  bool null() override { return value(); }
  bool boolean(bool /*unused*/) override { return value(); }
  bool number_integer(number_integer_t /*unused*/) override { return value(); }
  bool number_unsigned(number_unsigned_t /*unused*/) override { return value(); }
  bool number_float(number_float_t /*unused*/, const string_t& /*unused*/) override {
    return value();
  }
  bool string(string_t& /*unused*/) override { return value(); }
  bool binary(binary_t& /*unused*/) override { return value(); }
  bool start_object(std::size_t /*unused*/) override {
    open_.push_back(Level{true, {}, {}, 0});
    return true;
  }
  bool key(string_t& key) override {
    Level& level = open_.back();
    if (!level.keys.insert(key).second) {
      level.at = key;
      found = path();
      return false;
    }
    level.at = key;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t /*unused*/) override {
    open_.push_back(Level{false, {}, {}, 0});
    return true;
  }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t /*unused*/, const std::string& /*unused*/,
                   const nlohmann::detail::exception& /*unused*/) override {
    return false;
  }

 private:
  struct Level {
    bool object;
    std::set<std::string> keys;
    std::string at;     // the key being read (objects)
    std::size_t index;  // the item being read (arrays)
  };

  bool value() {
    if (!open_.empty() && !open_.back().object) {
      ++open_.back().index;
    }
    return true;
  }
  bool close() {
    open_.pop_back();
    return value();
  }
  [[nodiscard]] std::string path() const {
    std::string out;
    for (const Level& level : open_) {
      out += level.object ? (out.empty() ? "" : ".") + level.at
                          : "[" + std::to_string(level.index) + "]";
    }
    return out;
  }

  std::vector<Level> open_;
};

}  // namespace

std::optional<std::string> duplicateJsonKey(std::string_view text) {
  DuplicateKeys walker;
  try {
    nlohmann::json::sax_parse(text.begin(), text.end(), &walker);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // not JSON: the parser's own message says so
  }
  return walker.found;
}

int jsonNestingDepth(std::string_view text) {
  int depth = 0;
  int deepest = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      i += c == '\\' ? 1 : 0;
      inString = c != '"';
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

std::optional<std::string> controlCharacter(std::string_view text) {
  static constexpr std::string_view kHex = "0123456789ABCDEF";
  const auto named = [&](unsigned code) {
    return std::string("U+00") + kHex[code >> 4U] + kHex[code & 0xFU];
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) {
      return named(c);
    }
    // C1 controls, U+0080..U+009F: 0xC2 then 0x80..0x9F in UTF-8.
    if (c == 0xC2 && i + 1 < text.size()) {
      const auto next = static_cast<unsigned char>(text[i + 1]);
      if (next >= 0x80 && next <= 0x9F) {
        return named(next);
      }
    }
  }
  return std::nullopt;
}

std::string excerpt(std::string_view text) {
  const std::size_t characters = characterCount(text);
  if (characters <= kMaxQuotedCharacters) {
    return std::string(text);
  }
  return std::string(leadingCharacters(text, kMaxQuotedCharacters - 4)) + "\u2026 (" +
         std::to_string(characters) + " characters)";
}

std::string_view leadingCharacters(std::string_view text, std::size_t count) {
  const auto continuation = [&](std::size_t i) {
    return (static_cast<unsigned char>(text[i]) & 0xC0U) == 0x80U;
  };
  std::size_t cut = 0;
  for (std::size_t kept = 0; cut < text.size() && kept < count; ++cut) {
    kept += continuation(cut) ? 0 : 1;
  }
  while (cut < text.size() && continuation(cut)) {
    ++cut;
  }
  return text.substr(0, cut);
}

std::string quoted(std::string_view text) {
  return "\"" + excerpt(text) + "\"";
}

Result<double> parseNumber(std::string_view text) {
  const std::string_view body = trimmed(text);
  if (body.empty()) {
    return Error{"expected a number, got an empty value"};
  }
  // from_chars rejects a leading '+', which people write; accept it once.
  const std::string_view digits =
      body.front() == '+' && body.size() > 1 && body[1] != '-' ? body.substr(1) : body;
  double value = 0.0;
  const auto [end, code] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (code == std::errc::result_out_of_range) {
    return Error{quoted(body) + " is out of the range of a double"};
  }
  if (code != std::errc() || end != digits.data() + digits.size()) {
    return Error{quoted(body) + " is not a number"};
  }
  if (!std::isfinite(value)) {
    return Error{quoted(body) + " is not a finite number"};
  }
  return value;
}

Result<std::vector<double>> parseNumberList(std::string_view text, std::size_t count) {
  std::vector<double> values;
  std::size_t start = 0;
  std::size_t given = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    ++given;
    if (given <= count) {
      Result<double> number = parseNumber(part);
      if (!number) {
        return Error{"component " + std::to_string(given) + ": " + number.error().message()};
      }
      values.push_back(*number);
    }
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  if (given != count) {
    return Error{"expected " + std::to_string(count) + " comma-separated numbers, got " +
                 std::to_string(given) + " in " + quoted(text)};
  }
  return values;
}

Result<Eigen::Vector3d> parseVector3(std::string_view text) {
  ROTVIZ_TRY_ASSIGN(std::vector<double> values, parseNumberList(text, 3));
  return Eigen::Vector3d((values)[0], (values)[1], (values)[2]);
}

Result<Eigen::Vector2d> parseView(std::string_view text) {
  Result<std::vector<double>> view = parseNumberList(text, 2);
  if (!view) {
    return Error{view.error().message() + " (azimuth,elevation in degrees)"};
  }
  if (std::abs((*view)[1]) > 90.0) {
    return Error{"elevation must be within -90..90 degrees, got " + std::string(text)};
  }
  return Eigen::Vector2d((*view)[0], (*view)[1]);
}

Result<double> parseAngleRad(std::string_view text) {
  const std::string_view body = trimmed(text);
  const std::string shown = quoted(body);
  const auto expected = [&]() {
    return Error{"expected an angle such as 30, 30deg, 90°, 0.5rad, pi/2 or 2pi/3, got " + shown};
  };
  // The grammar (docs/math.md): [number] [pi | π] [/ N] [deg | ° | rad]. The unit is the
  // trailing run; an exponent (1e3) is followed by digits, so it never ends the text.
  std::string_view rest = body;
  std::string_view unit;
  for (const std::string_view u :
       {std::string_view("deg"), std::string_view("\u00b0"), std::string_view("rad")}) {
    if (rest.size() >= u.size() && rest.substr(rest.size() - u.size()) == u) {
      unit = u;
      rest = trimmed(rest.substr(0, rest.size() - u.size()));
      break;
    }
  }
  if (!rest.empty() && std::isalpha(static_cast<unsigned char>(rest.back())) != 0 &&
      !(rest.size() >= 2 && rest.substr(rest.size() - 2) == "pi")) {
    std::size_t start = rest.size();
    while (start > 0 && std::isalpha(static_cast<unsigned char>(rest[start - 1])) != 0) {
      --start;
    }
    if (start == 0) {
      return expected();  // a word, not a number with a unit
    }
    return Error{"unknown angle unit " + quoted(rest.substr(start)) + " in " + shown +
                 " (use deg, ° or rad; a bare number is in degrees)"};
  }
  double divisor = 1.0;
  if (const std::size_t slash = rest.rfind('/'); slash != std::string_view::npos) {
    const std::string_view digits = trimmed(rest.substr(slash + 1));
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos ||
        digits.size() > 9 || std::stod(std::string(digits)) == 0.0) {
      return Error{"angle " + shown + ": the divisor after / must be a whole number above 0"};
    }
    divisor = std::stod(std::string(digits));
    rest = trimmed(rest.substr(0, slash));
  }
  bool pi = false;
  for (const std::string_view p : {std::string_view("pi"), std::string_view("\u03c0")}) {
    if (rest.size() >= p.size() && rest.substr(rest.size() - p.size()) == p) {
      pi = true;
      rest = trimmed(rest.substr(0, rest.size() - p.size()));
      break;
    }
  }
  if (pi && (unit == "deg" || unit == "\u00b0")) {
    return Error{"angle " + shown + ": a multiple of π is in radians, not degrees"};
  }
  double factor = 1.0;
  if (pi && (rest.empty() || rest == "-" || rest == "+")) {
    factor = rest == "-" ? -1.0 : 1.0;
  } else if (rest.empty()) {
    return expected();
  } else {
    Result<double> value = parseNumber(rest);
    if (!value) {
      return Error{"angle " + shown + ": " + value.error().message()};
    }
    factor = *value;
  }
  if (pi) {
    return factor * std::numbers::pi / divisor;
  }
  if (unit == "rad") {
    return factor / divisor;
  }
  // Degrees as (d/180)·π: exact for 180, 90, 45, …, so "180deg" is exactly the double π.
  return (factor / divisor / 180.0) * std::numbers::pi;
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  const auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
      row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t above = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t bestDistance = 3;  // near misses only
  for (const std::string& candidate : candidates) {
    const std::size_t d = distance(word, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  return best;
}

Result<void> checkInside(const std::string& path, const std::string& root) {
  namespace fs = std::filesystem;
  const auto resolved = [](const std::string& p) -> Result<fs::path> {
    std::error_code error;
    fs::path out = fs::absolute(p, error);
    if (!error) {
      out = fs::weakly_canonical(out, error);
    }
    if (error) {
      return Error{p + ": cannot resolve: " + error.message()};
    }
    return out.has_filename() || !out.has_parent_path() ? out : out.parent_path();
  };
  ROTVIZ_TRY_ASSIGN(const fs::path base, resolved(root));
  ROTVIZ_TRY_ASSIGN(const fs::path target, resolved(path));
  const auto [inBase, inTarget] =
      std::mismatch(base.begin(), base.end(), target.begin(), target.end());
  if (inBase != base.end()) {
    return Error{path + ": outside the folder " + root + " (symbolic links followed)"};
  }
  return {};
}

Result<std::uintmax_t> checkInputFile(const std::string& path, std::uintmax_t maxBytes,
                                      const std::string& kind) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error == std::errc::too_many_symbolic_link_levels) {
    return Error{path + ": a loop of symbolic links"};
  }
  if (error || !std::filesystem::exists(status)) {
    return Error{path + ": no such file"};
  }
  if (!std::filesystem::is_regular_file(status)) {
    return Error{path + ": not a regular file"};
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) {
    return Error{path + ": cannot read: " + error.message()};
  }
  if (size > maxBytes) {
    return Error{path + ": " + std::to_string(size) + " bytes, more than the " + kind +
                 " limit of " + std::to_string(maxBytes)};
  }
  return size;
}

}  // namespace rotviz
