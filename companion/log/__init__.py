"""The flight log: its folder (written and read), flight.json's metadata, and the terminal display."""
