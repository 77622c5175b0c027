"""ProgressBar: the (done, total) callback drawn by tqdm; silent when disabled."""

import io

from drake_susp.core.progress import ProgressBar


def test_bar_counts_to_total_and_closes():
    out = io.StringIO()
    bar = ProgressBar("five_link parallel", stream=out, interval=0.0)
    for k in range(1, 51):
        bar(k, 50)
    text = out.getvalue()
    assert "five_link parallel" in text and "50/50" in text and "100%" in text
    assert bar._bar is None                      # closed at done == total
    assert text.endswith("\n")


def test_disabled_bar_writes_nothing():
    out = io.StringIO()
    bar = ProgressBar("quiet", enabled=False, stream=out)
    for k in range(1, 11):
        bar(k, 10)
    bar.close()
    assert out.getvalue() == ""


def test_interrupted_run_closes_in_context_manager():
    out = io.StringIO()
    try:
        with ProgressBar("sweep", stream=out, interval=0.0) as bar:
            bar(3, 10)
            raise KeyboardInterrupt
    except KeyboardInterrupt:
        pass
    assert bar._bar is None and "3/10" in out.getvalue()
