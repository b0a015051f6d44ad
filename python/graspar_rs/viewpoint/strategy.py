"""What a strategy is: an object that drives a :class:`~graspar_rs.viewpoint.session.Session`
and says how it ended (:class:`Outcome`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Protocol

from .records import Certificate, View
from .session import Session

__all__ = ["Outcome", "Strategy", "no_view_reason"]


@dataclass(frozen=True)
class Outcome:
    """How a strategy ended: the stop reason (a key of
    :data:`~graspar_rs.viewpoint.records.REASONS`), the answer (None: the loop takes the
    lowest feasible view seen) and the answer's certificate, when one was made."""

    reason: str
    answer: Optional[View] = None
    certificate: Optional[Certificate] = None


class Strategy(Protocol):
    """A camera-moving rule."""

    name: str

    def run(self, session: Session) -> Outcome: ...


def no_view_reason(session: Session) -> str:
    """Why a run that found no feasible grasp to start from ended: every view failed, or
    none had a feasible grasp."""
    return "view_failed" if not session.views and session.failures else "no_grasp"
