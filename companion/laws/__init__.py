"""Speed-law presets shipped with the package (TOML)."""
