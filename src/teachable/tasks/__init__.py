"""Task Concept Networks: the declarative description of learned tasks."""
