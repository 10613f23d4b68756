"""The office: Rosie's mobile robot in a building of rooms (Figure 1 of the paper)."""

from pathlib import Path

from teachable.domains import make_domain
from teachable.domains.office.dynamics import OfficeSimulator

DOMAIN = make_domain("office", Path(__file__).parent, OfficeSimulator)
