// Parsing of the scalar and vector values that rotation specs, flags and scene files share:
// finite numbers, comma-separated lists, and angles with units.
//
// Every function takes the whole text: trailing characters, NaN and infinities are errors.
// Messages say what was expected and quote what was given; the caller prefixes where the text
// came from (a flag, a key of a --rotation spec, a JSON path).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz {

// A finite decimal number ("1", "-2.5e-3").
Result<double> parseNumber(std::string_view text);

// Exactly `count` comma-separated finite numbers.
Result<std::vector<double>> parseNumberList(std::string_view text, std::size_t count);

// "X,Y,Z".
Result<Eigen::Vector3d> parseVector3(std::string_view text);

// "AZ,EL": a view's azimuth and elevation in degrees, the elevation within -90..90.
Result<Eigen::Vector2d> parseView(std::string_view text);

// An angle in radians: [number] [pi | π] [/N] [deg | ° | rad]. A bare number is in degrees
// ("30", "30deg", "90°", "360/7deg"); "0.5rad" is in radians, and so is a multiple of π
// ("pi/2", "2pi/3", "-π/4", "1.5pi rad"; with deg it is an error). N is a whole number above 0.
Result<double> parseAngleRad(std::string_view text);

// The candidate nearest to `word` within two edits (Levenshtein), for "did you mean"
// suggestions; empty when none is that near.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// A length with its unit ("3.3in", "8.5cm", "85mm", "240pt", "238.5bp"), in inches: positive
// (or zero, with `zero`), at most option::kMaxLengthInches. The error says what was expected,
// without the value's name.
Result<double> parseLength(std::string_view text, bool zero = false);
// The same in TeX points, exactly the number given when its unit is pt.
Result<double> parseLengthPoints(std::string_view text);

// The number of characters (UTF-8 code points; continuation bytes are not counted) of `text`.
std::size_t characterCount(std::string_view text);

// How deep the arrays and objects of JSON text nest (0: a bare value), by one pass over its
// bytes that skips strings; text that is not JSON gets the depth its brackets reach. Checked
// before a parser or a serialiser walks the value, as both do so recursively (or, with a
// callback, in time quadratic in the values).
int jsonNestingDepth(std::string_view text);

// The JSON path ("objects[2].color") of the first key that an object of `text` gives twice;
// nullopt when none does, or when the text is not JSON (the parser says so then). A JSON parser
// keeps the last of the two silently, so that a scene's typo or merge goes unseen.
std::optional<std::string> duplicateJsonKey(std::string_view text);

// The first control character of `text` (C0, DEL or C1), named as "U+0001"; nullopt when none.
std::optional<std::string> controlCharacter(std::string_view text);

// The most characters of a value that a message quotes: a scene's strings may hold what was
// not meant for a terminal or a CI log (a scene from elsewhere can name any file).
inline constexpr std::size_t kMaxQuotedCharacters = 20;

// The first `count` characters of `text` (all of it when it has fewer).
std::string_view leadingCharacters(std::string_view text, std::size_t count);

// `text` when it has at most kMaxQuotedCharacters characters, else its start (cut at a
// character boundary) and "… (N characters)".
std::string excerpt(std::string_view text);

// The excerpt of the text in double quotes, for messages.
std::string quoted(std::string_view text);

// Ok when `path`, its symbolic links followed as far as it exists, lies inside the folder
// `root` (resolved the same way); the error names the path and the folder.
Result<void> checkInside(const std::string& path, const std::string& root);

// The size of the file at `path`, once it is known to be a regular file of at most `maxBytes`;
// errors name the file, and the limit as the limit of a `kind` ("mesh file", "scene file").
Result<std::uintmax_t> checkInputFile(const std::string& path, std::uintmax_t maxBytes,
                                      const std::string& kind);

}  // namespace rotviz
