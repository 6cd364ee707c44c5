# Jupyter Book 1 (Sphinx) configuration of the trackride book.
# Keep jupyter-book < 2: version 2 downloads its web theme at build time and fails offline.
title: "trackride: off-road ride of a tracked vehicle, re-run"
author: the trackride project
copyright: "2026"
only_build_toc_files: true          # runs and notes not listed in the TOC are not pages
exclude_patterns: [_ext, "LAYOUT.md", "generated/**/.*"]

execute:
  execute_notebooks: "off"          # the papermill runs executed everything; the book only reads

parse:
  myst_enable_extensions: [amsmath, colon_fence, dollarmath, substitution]

bibtex_bibfiles: [references.bib]

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true
  use_multitoc_numbering: false
  extra_footer: "Built offline from the trackride repository; every figure links to its data."
  comments:
    hypothesis: false
    utterances: false

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""
  deepnote_url: ""

repository:
  url: ""

latex:
  latex_engine: pdflatex
  use_jupyterbook_latex: false      # it forces numbered figures, which would clash with the article's numbers

sphinx:
  local_extensions:
    offline_assets: _ext
    figure_alt: _ext                # alt text from the caption where a figure has none
    edition_footer: _ext            # the edition's version and commit on every page's footer
  extra_extensions:                 # the API reference page (api.md), from the docstrings
    - sphinx.ext.autodoc
    - sphinx.ext.autosummary
    - sphinx.ext.napoleon
  config:
    autodoc_member_order: bysource
    autodoc_typehints: none         # the numpydoc Parameters sections give types and units
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    html_context:
      default_mode: light           # an empty mode makes the theme log a console error
    html_favicon: _static/favicon.svg
    html_css_files: [tables.css]    # tables fit the text column (book/_static/tables.css)
    nb_render_markdown_format: myst  # markdown printed by code cells may hold math and roles
    nb_merge_streams: true
    numfig: false
    bibtex_reference_style: label
    bibtex_default_style: plain
    html_show_copyright: false
