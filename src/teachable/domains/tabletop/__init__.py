"""The tabletop domain: a fixed arm over a table of coloured blocks."""
