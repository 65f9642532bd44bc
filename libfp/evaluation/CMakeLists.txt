# Place recognition in the paper's Table 1 protocol and the peer baselines' descriptors.
fp_layer(evaluation
  SOURCES recognition_protocol.cpp rankers.cpp recognition_sets.cpp recognition_report.cpp
          baseline_rows.cpp place_descriptor.cpp appearance_histogram.cpp
          fourier_signature.cpp sift_descriptors.cpp visual_vocabulary.cpp bag_of_words.cpp
          recommended_recogniser.cpp
  DEPS fp_sensors fp_matching fp_opencv)
