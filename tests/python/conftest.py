"""pytest configuration: markers, and a LAMMPS instance fixture that is always closed."""

import pytest

from plantcell import testing as pt


def pytest_configure(config):
    config.addinivalue_line("markers", "mpi: runs lmp under mpirun with 1 and 2 ranks")
    config.addinivalue_line("markers", "slow: examples and long runs, not in the default suite")


@pytest.fixture
def lmp():
    """A quiet in-process LAMMPS instance, closed after the test."""
    instance = pt.new_lammps()
    yield instance
    instance.close()
