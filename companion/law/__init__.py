"""The speed law, pure: the G-law, the laws with their state, law files, and the speed decisions."""
