"""The mud-slump tutorial in ParaView (top view), after ./Allrun: see its README, bin/paraviewView.py."""
import os, sys  # noqa: E401
here = os.path.dirname(os.path.abspath(__file__))  # bin/ of this checkout, else of $CREVASSE_DIR (a copied case)
sys.path[:0] = [os.path.join(here, "../../..", "bin"), os.path.join(os.environ.get("CREVASSE_DIR", ""), "bin")]
import paraviewView  # noqa: E402
paraviewView.main(here, view="top")
