# Features, fingerprints and their uncertainty, the fingerprint builder and the .fp format.
fp_layer(model
  SOURCES feature.cpp fingerprint.cpp fingerprint_builder.cpp fingerprint_io.cpp packed_fingerprint.cpp
          place.cpp uncertainty.cpp
  DEPS fp_common)
