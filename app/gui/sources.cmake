# The desktop application's sources (added once the widgets library exists).
