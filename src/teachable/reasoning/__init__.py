"""Matching, internal search and regression: pure functions over states and action models."""
