# plugins: problems, encodings and algorithms added through the registry, exactly as a third
# party would add them.
