# Errors, atomic file writes, JSON, the INI schema, option tables and the ground-truth file format.
fp_layer(common
  SOURCES atomic_file.cpp ini_schema.cpp json_writer.cpp line_reader.cpp option_key.cpp
    truth_io.cpp
  DEPS mrpt::config mrpt::system)
