# Place recognition in the paper's Table 1 protocol and the peer baselines' descriptors.
fp_layer(evaluation
  SOURCES place_recognition.cpp place_descriptor.cpp appearance_histogram.cpp
          fourier_signature.cpp
  DEPS fp_sensors fp_matching fp_opencv)
