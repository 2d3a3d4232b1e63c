"""One small module per simulator: how the harness builds, drives and times it."""
