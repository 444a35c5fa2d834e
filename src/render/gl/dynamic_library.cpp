#include "dynamic_library.hpp"

#include <dlfcn.h>
#include <sys/stat.h>

namespace rotviz::render {

Result<DynamicLibrary> DynamicLibrary::open(const std::vector<std::string>& names,
                                            std::string_view what, std::string_view install) {
  std::string why = "no file to open";
  for (const std::string& name : names) {
    if (name.find('/') != std::string::npos) {
      struct stat info {};
      if (::stat(name.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
        why = name + ": not a regular file";
        continue;
      }
    }
    if (void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL); handle != nullptr) {
      DynamicLibrary library;
      library.handle_ = handle;
      library.what_ = what;
      // "libOSMesa.so.8" → "libOSMesa", as the messages name it.
      const std::size_t slash = name.rfind('/');
      library.file_ = name.substr(slash == std::string::npos ? 0 : slash + 1);
      library.file_ = library.file_.substr(0, library.file_.find(".so"));
      return library;
    }
    const char* reason = dlerror();
    why = reason != nullptr ? reason : name + ": cannot be loaded";
  }
  return Error{std::string(what) + ": cannot load " + (names.empty() ? "" : names.front()) + " (" +
               std::string(install) + "): " + why};
}

void* DynamicLibrary::symbol(const char* name) {
  void* address = handle_ != nullptr ? dlsym(handle_, name) : nullptr;
  if (address == nullptr && missing_.empty()) {
    missing_ = what_ + ": " + file_ + " has no " + name;
  }
  return address;
}

std::vector<std::string> libraryNames(const std::string& chosen, std::vector<std::string> names) {
  if (!chosen.empty()) {
    return {chosen};
  }
  return names;
}

}  // namespace rotviz::render
