"""Runs a notebook with nbclient (Debian's python3 kernel, ipykernel) and writes the N-th inline
PNG picture it shows to a file, for the image tests:

    run_notebook.py NOTEBOOK --image N --output FILE

Exit 1, with the cell's error, when a cell fails; 1 when the notebook shows fewer pictures."""
import argparse
import base64
import os
import sys

import nbclient
import nbformat

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("notebook")
parser.add_argument("--image", type=int, required=True, help="which picture, from 1")
parser.add_argument("--output", required=True)
args = parser.parse_args()

os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # the kernel debugger's start-up notes
notebook = nbformat.read(args.notebook, as_version=4)
client = nbclient.NotebookClient(notebook, timeout=300, kernel_name="python3",
                                 resources={"metadata": {"path": os.path.dirname(os.path.abspath(args.notebook))}})
try:
    client.execute()
except nbclient.exceptions.CellExecutionError as error:
    print("run_notebook: a cell failed:\n%s" % error, file=sys.stderr)
    sys.exit(1)
pictures = [output["data"]["image/png"] for cell in notebook.cells if cell.cell_type == "code"
            for output in cell.get("outputs", []) if "image/png" in output.get("data", {})]
print("run_notebook: %d inline pictures" % len(pictures))
if len(pictures) < args.image:
    print("run_notebook: no picture %d (the notebook shows %d)" % (args.image, len(pictures)),
          file=sys.stderr)
    sys.exit(1)
with open(args.output, "wb") as out:
    out.write(base64.b64decode(pictures[args.image - 1]))
