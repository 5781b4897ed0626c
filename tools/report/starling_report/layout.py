"""Figures made of one panel per problem."""
import math

import matplotlib.pyplot as plt


def panel_grid(count, panel_width, panel_height, max_columns=2):
    """A figure with count panels in rows of at most max_columns; returns (figure, flat axes)."""
    columns = min(max_columns, max(1, count))
    rows = math.ceil(count / columns)
    figure, axes = plt.subplots(rows, columns, figsize=(panel_width * columns, panel_height * rows),
                                layout="constrained", squeeze=False)
    return figure, list(axes.flat)
