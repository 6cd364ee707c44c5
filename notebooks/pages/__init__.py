"""The page modules of the book: one per notebook of ``notebooks/`` (its figures, tables and
glued words), and ``shared`` for what several model pages draw alike."""
