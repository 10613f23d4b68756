"""From English to semantic frames, and from message structures back to English."""
