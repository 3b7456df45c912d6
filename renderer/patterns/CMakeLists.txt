# Pattern sources: Gabor noise (2D and solid), the media gallery, fractalization (CPU only).
