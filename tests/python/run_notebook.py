"""Runs a notebook end to end in a fresh ipykernel (nbclient); fails on the first cell that
raises. Usage: run_notebook.py NOTEBOOK"""
import sys

import nbclient
import nbformat

notebook = nbformat.read(sys.argv[1], as_version=4)
nbclient.NotebookClient(notebook, timeout=120, kernel_name="python3",
                        resources={"metadata": {"path": "."}}).execute()
print(f"{sys.argv[1]}: {len(notebook.cells)} cells ran")
