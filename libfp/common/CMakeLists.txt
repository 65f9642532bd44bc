# Errors, atomic file writes, gzip in memory, JSON, the INI schema and option tables, the pose
# type, the line reader of the text formats and the ground-truth files.
fp_layer(common
  SOURCES allocation_cap.cpp atomic_file.cpp error_text.cpp file_kind.cpp gzip_bytes.cpp input_file.cpp ini_edit.cpp ini_schema.cpp json_writer.cpp
    line_reader.cpp pose.cpp option_key.cpp text_format.cpp truth_io.cpp truth_track.cpp
  DEPS mrpt::config mrpt::system)
find_package(ZLIB REQUIRED)
target_link_libraries(fp_common PRIVATE ZLIB::ZLIB)
