"""The reports: Markdown / HTML documents and their figures."""
