// What the web backend's units share (private to rotviz::render_web).
#pragma once

#include <string>
#include <string_view>

namespace rotviz::render {

// `text` as a JSON string that is safe inside an HTML <script> element: quotes, backslashes and
// control characters escaped, and <, > and & as \u escapes, so that no `</script>` or `<!--` can
// appear in it.
std::string jsonString(std::string_view text);

}  // namespace rotviz::render
