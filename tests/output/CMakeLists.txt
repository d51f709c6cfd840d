# Owned by the tests helper.
