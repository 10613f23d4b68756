"""The office domain: a mobile robot with one arm in a building of rooms."""
