# Place events: what the robot has at a place (PlaceEvent) and the rules that decide which frames
# are places (the distance / place type / dissimilarity trigger of topo-slam, the frame and
# distance rules of fp-extract). Below the SLAM core, above matching (the dissimilarity test).
fp_layer(events
  SOURCES place_event_trigger.cpp place_event_detector.cpp
  DEPS fp_matching)
