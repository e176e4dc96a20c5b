# Default settings and icons; installed with the program.
