"""Metrics, benchmark runners, tables and plots."""
