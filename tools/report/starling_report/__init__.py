"""Figures and HTML/Markdown pages from a starling results directory (docs/report.md)."""
