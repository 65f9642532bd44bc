# Learning the uncertainty bounds from experience with Ceres.
fp_layer(calibration
  SOURCES calibration.cpp experience.cpp discriminative_fit.cpp new_place_fit.cpp
          colour_weight_fit.cpp
  DEPS fp_evaluation fp_matching Ceres::ceres)
