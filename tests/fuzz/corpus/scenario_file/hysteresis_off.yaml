controller: {mode: event}
estimator: {hysteresis: {enabled: false, on_level: 0.6}, observer: continuous, cutoff_hz: 40}
sensors: {gear_ratio: 8, encoder_counts: 1024}
gait: {type: stand}
