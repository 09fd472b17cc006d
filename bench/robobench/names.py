# SPDX-License-Identifier: MIT
"""The file names of a reports directory's results, builds list, store and page: apart from the modules that
write them (pandas, jinja2), so that the command line knows its defaults without importing those."""

RESULTS_NAME, BUILDS_NAME = "results.csv", "builds.csv"
STORE_NAME = "store.csv"
REPORT_NAME = "report.html"
PAPER_TABLES = "paper/resource_tables.csv"  # the published tables, in the reports directory of the paper's project
