"""Figures made of one panel per problem."""
import math

import matplotlib.pyplot as plt

# A figure is at least this wide (inches), so that a single panel still fills a page's width.
MIN_WIDTH = 6.4


def panel_grid(count, panel_width, panel_height, max_columns=2):
    """A figure with count panels in rows of at most max_columns; returns (figure, flat axes)."""
    columns = min(max_columns, max(1, count))
    rows = math.ceil(count / columns)
    panel_width = max(panel_width, MIN_WIDTH / columns)
    figure, axes = plt.subplots(rows, columns, figsize=(panel_width * columns, panel_height * rows),
                                layout="constrained", squeeze=False)
    return figure, list(axes.flat)
