class FormatError(ValueError):
    """A file that is not what bics writes, or is damaged; the message names the file and the problem."""
