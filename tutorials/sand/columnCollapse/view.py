"""ParaView view of this tutorial (after ./Allrun), seen obliquely as in docs/gallery.md:

    pvpython view.py                                     a window; also writes crevasse.pvsm
    paraview --state=crevasse.pvsm                       that state in the ParaView GUI
    xvfb-run -a -s -noreset pvbatch view.py --screenshot view.png     headless, one image

See bin/paraviewView.py for what it shows (fields, walls, surface and cracks).
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
# this checkout's bin/ (or $CREVASSE_DIR's, for a copy of the case elsewhere)
bin_dir = os.path.join(here, "../../..", "bin")
if not os.path.isfile(os.path.join(bin_dir, "paraviewView.py")):
    bin_dir = os.path.join(os.environ.get("CREVASSE_DIR", ""), "bin")
sys.path.insert(0, bin_dir)
import paraviewView  # noqa: E402

paraviewView.main(here, view="oblique")
