// A shared library opened at run time (dlopen) and kept for the rest of the process: OSMesa's
// and EGL's drivers cannot be unloaded safely while LLVM's state lives. Private to
// rotviz::render_gl; the one loader both backends use.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz::render {

class DynamicLibrary {
 public:
  // The first of `names` that opens. A name with a '/' is a path, which must be a regular file:
  // a FIFO or a device named by a variable would block dlopen, or worse. The error names the
  // first name, `what` the library ("OSMesa") and says how to get it (`install`), with the last
  // name's reason.
  static Result<DynamicLibrary> open(const std::vector<std::string>& names, std::string_view what,
                                     std::string_view install);

  DynamicLibrary() = default;

  // A table of a library's functions, `Table` (which has a `Result<void> loaded`), filled by
  // `bindAll(library, table)` from the first of `names` that opens; `loaded` says why the
  // library or one of its functions is missing.
  template <typename Table, typename BindAll>
  static Table load(const std::vector<std::string>& names, std::string_view what,
                    std::string_view install, BindAll bindAll) {
    Table table;
    Result<DynamicLibrary> opened = open(names, what, install);
    if (!opened) {
      table.loaded = opened.error();
      return table;
    }
    DynamicLibrary library = std::move(opened).value();
    bindAll(library, table);
    table.loaded = library.bound();
    return table;
  }

  // Points `pointer` at the symbol `name` (null where the library has none, and the first such
  // name is kept for bound()).
  template <typename Pointer>
  void bind(Pointer& pointer, const char* name) {
    pointer = reinterpret_cast<Pointer>(symbol(name));
  }
  // Whether bind() found every symbol; else "OSMesa: libOSMesa has no NAME" for the first it
  // did not.
  [[nodiscard]] Result<void> bound() const {
    if (missing_.empty()) {
      return {};
    }
    return Error{missing_};
  }

 private:
  void* symbol(const char* name);

  void* handle_ = nullptr;  // never closed
  std::string what_;
  std::string file_;
  std::string missing_;
};

// The file names to open: `chosen` when it is not empty, else `names`.
std::vector<std::string> libraryNames(const std::string& chosen, std::vector<std::string> names);

}  // namespace rotviz::render
