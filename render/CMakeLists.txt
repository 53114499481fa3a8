# render library: filled by its issue.
