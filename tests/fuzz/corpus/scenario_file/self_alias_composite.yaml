terrain: &t {kind: composite, parts: [*t]}
