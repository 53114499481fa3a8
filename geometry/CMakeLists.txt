# geometry library: filled by its issue.
