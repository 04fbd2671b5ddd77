import matplotlib
import pytest

matplotlib.use("Agg")


@pytest.fixture(autouse=True)
def _live_widgets_enabled(monkeypatch):
    """Unit tests exercise the live ipywidgets sliders even when the build scripts set
    VCWING_STATIC_BUILD=1 for headless notebook execution (vcwing.interactive)."""
    monkeypatch.delenv("VCWING_STATIC_BUILD", raising=False)
