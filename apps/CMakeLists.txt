# One folder per command-line tool; each main() is one line over its App (libfp/tools).
add_subdirectory(fp-match)
add_subdirectory(fp-eval)
add_subdirectory(fp-calibrate)
add_subdirectory(fp-extract)
add_subdirectory(topo-slam)
add_subdirectory(fp-simulate)
