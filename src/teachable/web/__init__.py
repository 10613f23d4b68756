"""The web page: chat with the agent, watch the world on a map and see what it learned.

`server` holds the FastAPI app and `serve`; `session` serializes utterances and streams the
events to every open page; `views` turns the agent into the JSON the page draws (`schema`).
The page itself is plain HTML, CSS and JavaScript modules in `static/`, without a build step
and without anything loaded from the network."""
