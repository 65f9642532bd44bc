# Which frames are places: the distance / place type / dissimilarity rule and the source
# that turns a rawlog into a stream of place fingerprints.
fp_layer(events
  SOURCES place_events.cpp place_event_source.cpp
  DEPS fp_sensors fp_matching)
