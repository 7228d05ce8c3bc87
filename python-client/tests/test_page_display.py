"""The viewer's browser view from Python: inline in Jupyter and in the system's browser."""

import html
import re
import webbrowser

from leversc_fiji import Viewer

FIGURE = 97  # nothing answers there: these tests start no viewer


def iframe_src(markup):
    m = re.fullmatch(r'<iframe src="([^"]*)"[^>]*></iframe>', markup)
    assert m, markup
    return html.unescape(m.group(1))


def test_jupyter_shows_the_figures_page_inline(monkeypatch):
    monkeypatch.delenv("LEVERSC_TOKEN", raising=False)
    v = Viewer(figure=FIGURE, start=False)
    assert iframe_src(v._repr_html_()) == f"http://localhost:{3000 + FIGURE}/"
    assert v.browser_url == f"http://localhost:{3000 + FIGURE}/"
    v.close()


def test_with_a_token_the_page_is_opened_once_with_it(monkeypatch):
    monkeypatch.setenv("LEVERSC_TOKEN", "a&b c")
    v = Viewer(figure=FIGURE, start=False)
    assert iframe_src(v._repr_html_()) == f"http://localhost:{3000 + FIGURE}/?token=a%26b+c"
    assert '"a&b' not in v._repr_html_(), "the URL is escaped in the markup"
    v.close()


def test_browser_opens_the_page_in_the_system_browser(monkeypatch):
    monkeypatch.delenv("LEVERSC_TOKEN", raising=False)
    opened = []
    monkeypatch.setattr(webbrowser, "open", lambda url, *a, **k: opened.append(url) or True)
    v = Viewer(figure=FIGURE, host="127.0.0.1", start=False, token="s3")
    assert v.browser() == f"http://127.0.0.1:{3000 + FIGURE}/?token=s3"
    assert opened == [f"http://127.0.0.1:{3000 + FIGURE}/?token=s3"]
    v.close()
