"""Long-term memory: semantic (TCNs), procedural (rules) and episodic, in one SQLite file."""
