# CPack and desktop integration.
