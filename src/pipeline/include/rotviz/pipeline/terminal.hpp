// Text from input made safe to print: file names, scene keys and values, spec strings, batch
// fields and PNG text chunks reach messages and reports, and a raw ESC, BEL, CR or LF in them
// could recolour the terminal, move the cursor or forge a line ("rotviz: equal"). Every
// message and report line goes through terminalSafe at the point it is printed, so no path of
// input to the terminal is left out (--json output is escaped by JsonWriter instead).
#pragma once

#include <string>
#include <string_view>

namespace rotviz {

// Control characters (C0, DEL and the C1 range U+0080–U+009F, whose 8-bit forms terminals also
// obey) written as visible escapes: \n, \r, \t, \e, \a, or \xNN. Other bytes, UTF-8 included,
// stay as they are.
std::string terminalSafe(std::string_view text);

}  // namespace rotviz
