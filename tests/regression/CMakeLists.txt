# Regression cases run the kerf program on small decks.
