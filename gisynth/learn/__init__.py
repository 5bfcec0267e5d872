"""Repeated games with learning (Sec. IV-E, VI-B): hypotheses, switching, agents, sessions."""
