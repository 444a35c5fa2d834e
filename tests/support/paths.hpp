// Where the tests find the source tree, the build tree and the program under test.
//
// The paths are absolute and differ from one clone to the next, so they live in one generated
// unit (tests/CMakeLists.txt writes it) and no test file is compiled with them: every test
// object is then the same in each clone, and a fresh clone's build finds it in the compiler
// cache.
#pragma once

namespace rotviz::test {

const char* sourceDir();      // the source tree
const char* testDataDir();    // tests/data
const char* goldenDir();      // tests/golden
const char* badInputsDir();   // tests/bad-inputs
const char* galleryDir();     // examples/gallery
const char* testOutputDir();  // the build tree's tests/output (diff images, failed renders)
const char* rotvizExe();      // the rotviz executable

}  // namespace rotviz::test
