"""The tabletop: Rosie's arm over a table of blocks, with a pantry and a garbage beside it."""

from pathlib import Path

from teachable.domains import make_domain
from teachable.domains.tabletop.dynamics import TabletopSimulator

DOMAIN = make_domain("tabletop", Path(__file__).parent, TabletopSimulator)
