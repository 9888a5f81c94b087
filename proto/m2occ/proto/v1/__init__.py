"""Generated from occupancy.proto by proto/generate.sh; do not edit."""
