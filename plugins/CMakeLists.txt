# Run-time plugins (OMPL planners, URDF characters) land here; see issue "Plugins".
