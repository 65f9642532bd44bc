# Errors, atomic file writes, JSON, the INI schema and option tables, the pose type, the line
# reader of the text formats and the ground-truth file format.
fp_layer(common
  SOURCES atomic_file.cpp error_text.cpp input_file.cpp ini_schema.cpp json_writer.cpp line_reader.cpp pose.cpp option_key.cpp
    truth_io.cpp truth_track.cpp
  DEPS mrpt::config mrpt::system)
