# rotviz::image — RGBA8 images, PNG read (stb_image) and write (stb_image_write + libdeflate).
# Depends on nothing else in the project but rotviz::base.
find_library(ROTVIZ_LIBDEFLATE deflate REQUIRED)
find_path(ROTVIZ_LIBDEFLATE_INCLUDE libdeflate.h REQUIRED)
find_path(ROTVIZ_STB_INCLUDE stb/stb_image_write.h REQUIRED)
rotviz_library(image png.cpp png_decode.cpp diff.cpp stb_backend.cpp temporaries.cpp)
# The comparison repeats pixelmatch's arithmetic operation by operation (its counts are the
# contract): no fused multiply-adds, which would round differently.
set_source_files_properties(diff.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# SYSTEM: third-party headers, not ours to lint.
target_include_directories(rotviz_image SYSTEM PRIVATE ${ROTVIZ_LIBDEFLATE_INCLUDE} ${ROTVIZ_STB_INCLUDE})
target_link_libraries(rotviz_image PUBLIC rotviz::base PRIVATE ${ROTVIZ_LIBDEFLATE} $<BUILD_INTERFACE:rotviz_warnings>)
