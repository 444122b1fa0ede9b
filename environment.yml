# conda / mamba (and Binder): the same packages as `make lab` installs with pip.
name: sdofkit-course
channels:
  - conda-forge
dependencies:
  - python=3.11
  - numpy>=1.26
  - scipy>=1.11
  - sympy>=1.12
  - matplotlib>=3.8
  - ipywidgets>=8.1
  - jupyterlab>=4.2
  - ipykernel>=6.29
  - pip
  - pip:
      - -e ".[test,book]"
