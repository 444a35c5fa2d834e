#include "rotviz/scene/values.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <system_error>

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

std::string quoted(std::string_view text) {
  return "\"" + std::string(text) + "\"";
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
        return Error{"component " + std::to_string(given) + ": " + number.error().message};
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
  Result<std::vector<double>> values = parseNumberList(text, 3);
  if (!values) {
    return values.error();
  }
  return Eigen::Vector3d((*values)[0], (*values)[1], (*values)[2]);
}

Result<double> parseAngleRad(std::string_view text) {
  const std::string_view body = trimmed(text);
  // The unit is the trailing run of letters (the exponent of 1e3 is followed by digits, so it
  // is never trailing).
  std::size_t unitStart = body.size();
  while (unitStart > 0 && std::isalpha(static_cast<unsigned char>(body[unitStart - 1])) != 0) {
    --unitStart;
  }
  const std::string_view unit = body.substr(unitStart);
  const std::string_view number = body.substr(0, unitStart);
  const bool radians = unit == "rad";
  if (number.empty()) {
    return Error{"expected an angle such as 30deg or 0.5rad, got " + quoted(body)};
  }
  if (!radians && !unit.empty() && unit != "deg") {
    return Error{"unknown angle unit " + quoted(unit) + " in " + quoted(body) +
                 " (use deg or rad; a bare number is in degrees)"};
  }
  Result<double> value = parseNumber(number);
  if (!value) {
    return Error{"angle " + quoted(body) + ": " + value.error().message};
  }
  // Degrees as (d/180)·π: exact for 180, 90, 45, …, so "180deg" is exactly the double π.
  return radians ? *value : (*value / 180.0) * std::numbers::pi;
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

Result<std::uintmax_t> checkInputFile(const std::string& path, std::uintmax_t maxBytes,
                                      const std::string& kind) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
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
