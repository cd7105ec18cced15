site_name: SUR Sandbox
site_description: >-
  Multi-robot simulation sandbox for spherical underwater robots, reproducing fuzzy path
  planning among static and moving obstacles.
repo_name: sur-sandbox
docs_dir: docs
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Environment: environment.md
  - Controllers: controllers.md
  - Studies: studies.md
  - Reproduction: reproduction.md
  - The paper: paper.md
  - Learning: learning.md
  - Performance: performance.md
  - Architecture: architecture.md
  - API reference:
      - Environment: api/sandbox.md
      - Controllers: api/agents.md
      - Entry points: api/experiments.md

# The generated tables under figures/ are included into pages (snippets) and linked from them.
not_in_nav: |
  /figures/*.md

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: [docs]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: google
            docstring_options:
              returns_named_value: false
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            merge_init_into_class: true
            show_signature_annotations: true
            separate_signature: true
