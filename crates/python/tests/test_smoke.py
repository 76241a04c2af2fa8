"""Import smoke test and the exception hierarchy."""

import ahv


def test_import_and_version():
    assert isinstance(ahv.__version__, str)
    assert ahv.__version__.count(".") == 2


def test_exception_hierarchy():
    assert issubclass(ahv.ConfigError, ahv.AhvError)
    assert issubclass(ahv.InputError, ahv.AhvError)
    assert issubclass(ahv.AhvError, Exception)
