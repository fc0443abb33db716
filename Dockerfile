# The moorlab image: the API (`moorlab serve`) and the workers (`moorlab worker`) share it.
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1

WORKDIR /src
COPY pyproject.toml README.md ./
COPY engine ./engine
COPY moorlab ./moorlab
COPY store ./store
COPY workers ./workers
COPY app ./app
RUN pip install . && rm -rf /src

RUN useradd --create-home --uid 10001 moorlab
USER moorlab
WORKDIR /home/moorlab

EXPOSE 8000
# SIGTERM stops the API and lets a worker put its running job back in the queue
STOPSIGNAL SIGTERM
CMD ["moorlab", "serve", "--host", "0.0.0.0", "--port", "8000", "--workers", "0"]
