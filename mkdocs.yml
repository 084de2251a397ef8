site_name: vhks
site_description: Shape search by volumetric heat kernel signatures
docs_dir: docs
strict: true
validation:
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: false
            members_order: source
            merge_init_into_class: true
            show_signature_annotations: true
            separate_signature: true
            filters: ["!^_"]
nav:
  - Home: index.md
  - The method: method.md
  - Python API:
      - python-api.md
      - Reference:
          - vhks: reference/index.md
          - vhks.describe: reference/describe.md
          - vhks.mesh: reference/mesh.md
          - vhks.mesh_headers: reference/mesh_headers.md
          - vhks.orientation: reference/orientation.md
          - vhks.rays: reference/rays.md
          - vhks.sheets: reference/sheets.md
          - vhks.voxelize: reference/voxelize.md
          - vhks.laplacian: reference/laplacian.md
          - vhks.spectrum: reference/spectrum.md
          - vhks.lanczos: reference/lanczos.md
          - vhks.signatures: reference/signatures.md
          - vhks.bof: reference/bof.md
          - vhks.recipe: reference/recipe.md
          - vhks.surface: reference/surface.md
          - vhks.solid_surface: reference/solid_surface.md
          - vhks.harmonics: reference/harmonics.md
          - vhks.thickness: reference/thickness.md
          - vhks.spatial_bag: reference/spatial_bag.md
          - vhks.shape_distribution: reference/shape_distribution.md
          - vhks.synthetic: reference/synthetic.md
          - vhks.render: reference/render.md
          - vhks.evaluation.metrics: reference/evaluation.metrics.md
          - vhks.evaluation.transformations: reference/evaluation.transformations.md
          - vhks.evaluation.benchmark: reference/evaluation.benchmark.md
          - vhks.evaluation.plots: reference/evaluation.plots.md
          - vhks.evaluation.report: reference/evaluation.report.md
          - vhks.threads: reference/threads.md
          - vhks.errors: reference/errors.md
          - vhks.cli: reference/cli.md
          - vhks.client: reference/client.md
  - Command line: cli.md
  - The service:
      - service/index.md
      - HTTP API: service/api.md
      - Errors: service/errors.md
      - Settings: service/settings.md
      - Limits and failures: service/limits.md
      - Operating it: service/operating.md
      - Running on a cluster: service/cluster.md
  - Search page: search-page.md
  - Data: data.md
  - Benchmarks:
      - benchmarks.md
      - Results: results/index.md
      - Core benchmark: results/core.md
      - Recorded:
          - Core benchmark: results/recorded/core.md
          - Retrieval: results/recorded/retrieval.md
          - Bag variants: results/recorded/bag-variants.md
          - Isometry on TOSCA-5k: results/recorded/isometry.md
          - Soups: results/recorded/soups.md
          - Solids: results/recorded/solids.md
          - Service: results/recorded/service.md
          - Figures behind the defaults: results/recorded/defaults.md
