"""``gisynth view``: one self-contained HTML page of a spec's world, regions, plays, strategy and
learning. ``data`` gathers what the page shows from a solution, ``html`` lays it out."""
