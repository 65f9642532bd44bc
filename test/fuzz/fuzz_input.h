// What the libFuzzer harnesses share: the input as text, and as a file for the parsers that
// take a path (one per process, in /dev/shm or /tmp, rewritten for every input).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace fp::fuzz {

inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// The folder of the input files: /dev/shm (tmpfs) when there is one. On /tmp, an ext4 disk
/// here, rewriting a file with O_TRUNC makes ext4 write its blocks back at every close (its
/// replace-by-truncate heuristic, auto_da_alloc): that cost the file-based harnesses (INI,
/// truth) most of their time, at ~300 runs per second.
inline std::string InputFolder() {
  return ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
}

/// `data` written to this process's input file; its path.
inline const std::string& AsFile(const std::uint8_t* data, std::size_t size,
                                 const char* extension) {
  static const std::string path =
      InputFolder() + "/fp_fuzz_" + std::to_string(::getpid()) + "." + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace fp::fuzz
