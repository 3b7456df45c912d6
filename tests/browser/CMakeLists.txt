# Browser tests (label browser): Debian chromium driven by playwright-core.
